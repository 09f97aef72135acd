//! Room recipes: what furniture and small objects each room type gets, and how they relate
//! (cushions on the couch, chairs around the table, a mirror over the sink). Every draw comes
//! from the room's seeded generator in a fixed order, so a recipe change changes houses.

use super::furnish::Furnisher;
use crate::catalog::{Category, RoomType};
use crate::furniture::Size;

impl Furnisher<'_> {
    /// Windows in the outside walls, then the room type's recipe.
    pub(super) fn furnish(mut self) {
        self.windows();
        match self.room_type() {
            RoomType::LivingRoom => self.living_room(),
            RoomType::Kitchen => self.kitchen(),
            RoomType::DiningRoom => self.dining_room(),
            RoomType::Bedroom => self.bedroom(),
            RoomType::Bathroom => self.bathroom(),
            RoomType::Office => self.office(),
            RoomType::LaundryRoom => self.laundry_room(),
            RoomType::Hallway => self.hallway(),
        }
    }

    fn living_room(&mut self) {
        let couch_t = self.template(Category::Couch, Size::Standard);
        if let Some(couch) = self.against_wall(&couch_t, 0.0, 0.02) {
            let n = self.count(1, 3);
            self.some_on(&couch, Category::Cushion, n, n, Size::Standard);
            if self.chance(0.5) {
                let t = self.template(Category::Picture, Size::Standard);
                let _ = self.above(&couch, &t, 1.3);
            }
            let table_t = self.template(Category::CoffeeTable, Size::Standard);
            if self.chance(0.7) {
                let rug = self.template(Category::Rug, Size::Standard);
                let _ = self.in_front(&couch, &rug, 0.1, false);
            }
            if self.chance(0.85)
                && let Some(table) = self.in_front(&couch, &table_t, 0.45, false)
            {
                self.some_on(&table, Category::Cup, 0, 1, Size::Standard);
                self.some_on(&table, Category::Book, 0, 1, Size::Standard);
            }
            if self.chance(0.7) {
                let lamp = self.template(Category::Lamp, Size::Standard);
                let side = if self.chance(0.5) { -1.0 } else { 1.0 };
                let _ = self.beside(&couch, &lamp, side);
            }
        }
        let stand_t = self.template(Category::TvStand, Size::Standard);
        if self.chance(0.9)
            && let Some(stand) = self.against_wall(&stand_t, 0.0, 0.02)
        {
            let tv = self.template(Category::Tv, Size::Standard);
            let _ = self.on(&stand, &tv);
        }
        self.some(Category::Plant, 0, 2);
        if self.chance(0.5) {
            let t = self.template(Category::Shelf, Size::Standard);
            if let Some(shelf) = self.against_wall(&t, 0.0, 0.02) {
                self.some_on(&shelf, Category::Book, 2, 7, Size::Standard);
                self.some_on(&shelf, Category::Vase, 0, 1, Size::Standard);
            }
        }
        self.some(Category::Chair, 0, 1);
        self.hang(Category::Picture, 0, 2, 1.3);
        if self.chance(0.4) {
            self.hang(Category::Clock, 1, 1, 1.9);
        }
    }

    fn kitchen(&mut self) {
        let fridge = self.template(Category::Refrigerator, Size::Standard);
        let _ = self.against_wall(&fridge, 0.0, 0.02);
        let stove_t = self.template(Category::Stove, Size::Standard);
        if let Some(stove) = self.against_wall(&stove_t, 0.0, 0.02) {
            if self.chance(0.6) {
                let pan = self.template(Category::Pan, Size::Standard);
                let _ = self.on(&stove, &pan);
            }
            if self.chance(0.4) {
                let kettle = self.template(Category::Kettle, Size::Standard);
                let _ = self.on(&stove, &kettle);
            }
        }
        let sink = self.template(Category::Sink, Size::Standard);
        let _ = self.against_wall(&sink, 0.0, 0.02);
        for _ in 0..self.count(1, 2) {
            let t = self.template(Category::Counter, Size::Standard);
            if let Some(counter) = self.against_wall(&t, 0.0, 0.02) {
                if self.chance(0.6) {
                    let m = self.template(Category::Microwave, Size::Standard);
                    let _ = self.on(&counter, &m);
                }
                if self.chance(0.3) {
                    let k = self.template(Category::Kettle, Size::Standard);
                    let _ = self.on(&counter, &k);
                }
                self.some_on(&counter, Category::Cup, 0, 2, Size::Standard);
                self.some_on(&counter, Category::Bottle, 0, 2, Size::Standard);
            }
        }
        if self.chance(0.5) {
            self.some(Category::Oven, 1, 1);
        }
        self.some(Category::Cabinet, 0, 2);
        if self.chance(0.7) {
            self.some(Category::TrashCan, 1, 1);
        }
        if self.chance(0.35) {
            let t = self.template(Category::Table, Size::Standard);
            if let Some(table) = self.near_centre(&t, 0.3) {
                let n = self.count(2, 4);
                self.chairs_around(&table, n);
            }
        }
        if self.chance(0.3) {
            self.hang(Category::Clock, 1, 1, 1.9);
        }
    }

    fn dining_room(&mut self) {
        let t = self.template(Category::Table, Size::Standard);
        if let Some(table) = self.near_centre(&t, 0.3) {
            let n = self.count(2, 6);
            self.chairs_around(&table, n);
            self.some_on(&table, Category::Cup, 0, 3, Size::Standard);
            self.some_on(&table, Category::Bottle, 0, 1, Size::Standard);
            if self.chance(0.5) {
                let vase = self.template(Category::Vase, Size::Standard);
                let _ = self.on(&table, &vase);
            }
        }
        if self.chance(0.5) {
            let t = self.template(Category::Cabinet, Size::Standard);
            if let Some(cabinet) = self.against_wall(&t, 0.0, 0.02) {
                self.some_on(&cabinet, Category::Vase, 0, 1, Size::Standard);
            }
        }
        self.some(Category::Plant, 0, 2);
        self.hang(Category::Picture, 0, 2, 1.3);
        if self.chance(0.3) {
            self.some(Category::Lamp, 1, 1);
        }
    }

    fn bedroom(&mut self) {
        let bed_t = self.template(Category::Bed, Size::Standard);
        if let Some(bed) = self.against_wall(&bed_t, 0.0, 0.02) {
            let n = self.count(1, 2);
            self.some_on(&bed, Category::Pillow, n, n, Size::Standard);
            let sides: &[f32] = if self.chance(0.5) {
                &[-1.0, 1.0]
            } else {
                &[1.0]
            };
            for &side in sides {
                let t = self.template(Category::Nightstand, Size::Standard);
                if let Some(stand) = self.beside(&bed, &t, side)
                    && self.chance(0.7)
                {
                    let lamp = self.template(Category::Lamp, Size::Small);
                    let _ = self.on(&stand, &lamp);
                }
            }
            if self.chance(0.4) {
                let rug = self.template(Category::Rug, Size::Standard);
                let _ = self.in_front(&bed, &rug, 0.05, false);
            }
        }
        if self.chance(0.6) {
            self.some(Category::Wardrobe, 1, 1);
        }
        if self.chance(0.5) {
            let t = self.template(Category::Dresser, Size::Standard);
            if let Some(dresser) = self.against_wall(&t, 0.0, 0.02) {
                self.some_on(&dresser, Category::Vase, 0, 1, Size::Standard);
                self.some_on(&dresser, Category::Book, 0, 2, Size::Standard);
                if self.chance(0.5) {
                    let m = self.template(Category::Mirror, Size::Standard);
                    let _ = self.above(&dresser, &m, 1.1);
                }
            }
        }
        if self.chance(0.3) {
            self.some(Category::Backpack, 1, 1);
        }
        if self.chance(0.3) {
            self.some(Category::Chair, 1, 1);
        }
        if self.chance(0.3) {
            self.some(Category::Plant, 1, 1);
        }
        self.hang(Category::Picture, 0, 2, 1.3);
        if self.chance(0.3) {
            self.hang(Category::Clock, 1, 1, 1.9);
        }
    }

    fn bathroom(&mut self) {
        self.some(Category::Toilet, 1, 1);
        let sink_t = self.template(Category::Sink, Size::Standard);
        if let Some(sink) = self.against_wall(&sink_t, 0.0, 0.02)
            && self.chance(0.9)
        {
            let m = self.template(Category::Mirror, Size::Standard);
            let _ = self.above(&sink, &m, 1.15);
        }
        if self.chance(0.7) {
            self.some(Category::Bathtub, 1, 1);
        }
        self.hang(Category::Towel, 1, 2, 0.9);
        if self.chance(0.6) {
            self.some(Category::TrashCan, 1, 1);
        }
        if self.chance(0.3) {
            self.some(Category::Cabinet, 1, 1);
        }
        if self.chance(0.3) {
            let rug = self.template(Category::Rug, Size::Standard);
            let _ = self.near_centre(&rug, 0.2);
        }
    }

    fn office(&mut self) {
        let desk_t = self.template(Category::Desk, Size::Standard);
        if let Some(desk) = self.against_wall(&desk_t, 0.0, 0.02) {
            let chair = self.template(Category::OfficeChair, Size::Standard);
            let _ = self.in_front(&desk, &chair, 0.05, true);
            let screen = if self.chance(0.6) {
                Category::Laptop
            } else {
                Category::Monitor
            };
            let t = self.template(screen, Size::Standard);
            let _ = self.on(&desk, &t);
            if self.chance(0.5) {
                let lamp = self.template(Category::Lamp, Size::Small);
                let _ = self.on(&desk, &lamp);
            }
            self.some_on(&desk, Category::Book, 0, 2, Size::Standard);
            self.some_on(&desk, Category::Cup, 0, 1, Size::Standard);
        }
        if self.chance(0.7) {
            let t = self.template(Category::Shelf, Size::Standard);
            if let Some(shelf) = self.against_wall(&t, 0.0, 0.02) {
                self.some_on(&shelf, Category::Book, 3, 9, Size::Standard);
            }
        }
        if self.chance(0.5) {
            self.some(Category::Plant, 1, 1);
        }
        if self.chance(0.5) {
            self.some(Category::TrashCan, 1, 1);
        }
        if self.chance(0.4) {
            self.some(Category::Backpack, 1, 1);
        }
        self.hang(Category::Picture, 0, 1, 1.3);
        if self.chance(0.3) {
            self.hang(Category::Clock, 1, 1, 1.9);
        }
    }

    fn laundry_room(&mut self) {
        self.some(Category::WashingMachine, 1, 1);
        if self.chance(0.7) {
            self.some(Category::ClothesDryer, 1, 1);
        }
        if self.chance(0.8) {
            self.some(Category::LaundryBasket, 1, 1);
        }
        if self.chance(0.6) {
            let t = self.template(Category::Shelf, Size::Standard);
            if let Some(shelf) = self.against_wall(&t, 0.0, 0.02) {
                self.some_on(&shelf, Category::Towel, 1, 4, Size::Small);
                self.some_on(&shelf, Category::Bottle, 0, 2, Size::Standard);
            }
        }
        if self.chance(0.4) {
            self.some(Category::Cabinet, 1, 1);
        }
        if self.chance(0.3) {
            self.some(Category::TrashCan, 1, 1);
        }
    }

    fn hallway(&mut self) {
        if self.chance(0.5) {
            self.some(Category::Plant, 1, 1);
        }
        if self.chance(0.5) {
            self.some(Category::CoatRack, 1, 1);
        }
        if self.chance(0.4) {
            self.some(Category::Bench, 1, 1);
        }
        if self.chance(0.4) {
            self.some(Category::ShoeRack, 1, 1);
        }
        if self.chance(0.4) {
            let rug = self.template(Category::Rug, Size::Standard);
            let _ = self.near_centre(&rug, 0.2);
        }
        if self.chance(0.3) {
            self.hang(Category::Mirror, 1, 1, 1.1);
        }
        self.hang(Category::Picture, 0, 2, 1.3);
        if self.chance(0.3) {
            self.some(Category::Lamp, 1, 1);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::generate::sample_houses;

    #[test]
    fn each_room_gets_only_what_its_recipe_places() {
        for house in sample_houses() {
            for o in &house.objects {
                let room_type = house.rooms[o.room as usize].room_type;
                assert!(
                    matches!(o.category, Category::Window | Category::Door)
                        || room_type.contents().contains(&o.category),
                    "seed {}: a {} in a {room_type}",
                    house.seed,
                    o.category
                );
            }
        }
    }

    #[test]
    fn small_objects_rest_on_the_furniture_their_recipe_names() {
        use Category::*;
        let always_supported = [
            Cushion, Pillow, Cup, Book, Vase, Bottle, Tv, Pan, Kettle, Microwave, Laptop, Monitor,
        ];
        for house in sample_houses() {
            for o in &house.objects {
                match o.support.and_then(|id| house.object(id)) {
                    Some(parent) => assert!(
                        o.category.rests_on().contains(&parent.category),
                        "seed {}: a {} on a {}",
                        house.seed,
                        o.category,
                        parent.category
                    ),
                    None => assert!(
                        !always_supported.contains(&o.category),
                        "seed {}: {} {} stands on the floor",
                        house.seed,
                        o.category,
                        o.id
                    ),
                }
            }
        }
    }

    #[test]
    fn lamps_and_towels_take_the_small_form_on_furniture() {
        for house in sample_houses() {
            for o in &house.objects {
                let height = o.bounds().size().z;
                match (o.category, o.support.is_some()) {
                    (Category::Lamp, true) => assert!(height < 0.6, "table lamp {height}"),
                    (Category::Lamp, false) => assert!(height > 1.5, "floor lamp {height}"),
                    (Category::Towel, true) => assert!(height < 0.1, "folded towel {height}"),
                    (Category::Towel, false) => assert!(height > 0.6, "hanging towel {height}"),
                    _ => {}
                }
            }
        }
    }

    #[test]
    fn the_rooms_sampled_get_their_first_pieces() {
        // The first piece of these recipes has fitted in every room of this kind sampled.
        // Beds and dining tables come first in theirs too but often do not fit (mostly the
        // floor kept clear for door swings leaves no room), so they are not required here.
        let anchors: &[(RoomType, &[Category])] = &[
            (RoomType::LivingRoom, &[Category::Couch]),
            (
                RoomType::Kitchen,
                &[Category::Refrigerator, Category::Stove, Category::Sink],
            ),
            (RoomType::Bathroom, &[Category::Toilet]),
            (RoomType::LaundryRoom, &[Category::WashingMachine]),
        ];
        for house in sample_houses() {
            for room in &house.rooms {
                let needed = anchors
                    .iter()
                    .filter(|(t, _)| *t == room.room_type)
                    .flat_map(|(_, c)| c.iter());
                for category in needed {
                    assert!(
                        house.objects_in(room.id).any(|o| o.category == *category),
                        "seed {}: room {} ({}) has no {category}",
                        house.seed,
                        room.id,
                        room.room_type
                    );
                }
            }
        }
    }
}
