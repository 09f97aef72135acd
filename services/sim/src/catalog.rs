//! The closed vocabulary of the simulator: room types, object categories named like HM3D's
//! labels, and named colours with their RGB.

use std::fmt;

use serde::{Deserialize, Serialize};

/// Declares a closed, serde-named enum with `ALL`, `label()` and `from_label()`.
macro_rules! vocabulary {
    ($(#[$meta:meta])* $name:ident { $($variant:ident => $label:literal),+ $(,)? }) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
        pub enum $name {
            $(#[serde(rename = $label)] $variant),+
        }

        impl $name {
            /// Every value, in declaration order.
            pub const ALL: &'static [$name] = &[$($name::$variant),+];

            /// The lower-case name used in labels, questions and JSON.
            pub fn label(self) -> &'static str {
                match self { $($name::$variant => $label),+ }
            }

            /// The value whose [`label`](Self::label) is `label`.
            pub fn from_label(label: &str) -> Option<Self> {
                match label { $($label => Some($name::$variant),)+ _ => None }
            }
        }

        impl fmt::Display for $name {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(self.label())
            }
        }
    };
}

vocabulary! {
    /// What a room is used for (HM3D region names).
    RoomType {
        LivingRoom => "living room",
        Kitchen => "kitchen",
        DiningRoom => "dining room",
        Bedroom => "bedroom",
        Bathroom => "bathroom",
        Office => "office",
        Hallway => "hallway",
        LaundryRoom => "laundry room",
    }
}

vocabulary! {
    /// An object category, named like HM3D's semantic labels.
    Category {
        Bed => "bed",
        Pillow => "pillow",
        Nightstand => "nightstand",
        Lamp => "lamp",
        Wardrobe => "wardrobe",
        Dresser => "dresser",
        Mirror => "mirror",
        Rug => "rug",
        Picture => "picture",
        Clock => "clock",
        Backpack => "backpack",
        Couch => "couch",
        Cushion => "cushion",
        CoffeeTable => "coffee table",
        Tv => "tv",
        TvStand => "tv stand",
        Plant => "plant",
        Shelf => "shelf",
        Book => "book",
        Table => "table",
        Chair => "chair",
        Vase => "vase",
        Refrigerator => "refrigerator",
        Stove => "stove",
        Oven => "oven",
        Microwave => "microwave",
        Counter => "counter",
        Sink => "sink",
        Kettle => "kettle",
        Pan => "pan",
        Cup => "cup",
        Bottle => "bottle",
        Cabinet => "cabinet",
        TrashCan => "trash can",
        Toilet => "toilet",
        Bathtub => "bathtub",
        Towel => "towel",
        WashingMachine => "washing machine",
        ClothesDryer => "clothes dryer",
        LaundryBasket => "laundry basket",
        Desk => "desk",
        OfficeChair => "office chair",
        Laptop => "laptop",
        Monitor => "monitor",
        Door => "door",
        Window => "window",
        Bench => "bench",
        CoatRack => "coat rack",
        ShoeRack => "shoe rack",
    }
}

vocabulary! {
    /// A colour name a person would use; [`ColourName::rgb`] is how it renders.
    ColourName {
        White => "white",
        Black => "black",
        Gray => "gray",
        Brown => "brown",
        DarkBrown => "dark brown",
        Beige => "beige",
        Red => "red",
        Blue => "blue",
        DarkBlue => "dark blue",
        LightBlue => "light blue",
        Green => "green",
        DarkGreen => "dark green",
        Yellow => "yellow",
        Orange => "orange",
        Pink => "pink",
        Purple => "purple",
        Silver => "silver",
    }
}

impl ColourName {
    /// The sRGB colour this name renders as.
    pub fn rgb(self) -> [u8; 3] {
        match self {
            Self::White => [236, 236, 232],
            Self::Black => [34, 34, 36],
            Self::Gray => [128, 128, 130],
            Self::Brown => [134, 86, 48],
            Self::DarkBrown => [78, 50, 30],
            Self::Beige => [214, 196, 160],
            Self::Red => [186, 40, 40],
            Self::Blue => [44, 84, 196],
            Self::DarkBlue => [28, 38, 104],
            Self::LightBlue => [150, 192, 232],
            Self::Green => [60, 156, 64],
            Self::DarkGreen => [34, 92, 44],
            Self::Yellow => [232, 200, 48],
            Self::Orange => [232, 128, 36],
            Self::Pink => [232, 150, 184],
            Self::Purple => [118, 58, 150],
            Self::Silver => [192, 196, 202],
        }
    }
}

impl Category {
    /// The colours an object of this category plausibly has (its main visible part).
    pub fn colours(self) -> &'static [ColourName] {
        use ColourName::*;
        match self {
            Self::Bed => &[White, Blue, Gray, Green, Pink, Beige, Red, Yellow],
            Self::Pillow | Self::Cushion => &[White, Red, Blue, Yellow, Green, Orange, Purple],
            Self::Nightstand | Self::Dresser | Self::Wardrobe | Self::Cabinet => {
                &[Brown, DarkBrown, White, Gray, Black]
            }
            Self::Lamp => &[White, Black, Beige, Yellow],
            Self::Mirror => &[Silver],
            Self::Rug => &[Red, Blue, Beige, Gray, Green, Purple, Orange],
            Self::Picture => &[Blue, Red, Green, Yellow, Orange, Purple],
            Self::Clock => &[White, Black, Silver, Red],
            Self::Backpack => &[Black, Red, Blue, Green, Orange],
            Self::Couch => &[Gray, Blue, Red, Green, Beige, Brown, Black, DarkBlue],
            Self::CoffeeTable | Self::Table | Self::Desk | Self::TvStand | Self::Shelf => {
                &[Brown, DarkBrown, White, Black, Gray]
            }
            Self::Tv | Self::Monitor | Self::Laptop => &[Black, Silver, Gray],
            Self::Plant => &[Green, DarkGreen],
            Self::Book => &[Red, Blue, Green, Yellow, Orange, White, Purple, DarkBlue],
            Self::Chair => &[Brown, Black, White, Red, Gray, Green],
            Self::OfficeChair => &[Black, Gray, Blue, Red],
            Self::Vase => &[White, Blue, Red, Green, Yellow],
            Self::Refrigerator => &[White, Silver, Black],
            Self::Stove | Self::Oven | Self::Microwave => &[Black, Silver, White],
            Self::Counter => &[White, Gray, Beige, Black],
            Self::Sink | Self::Toilet | Self::Bathtub => &[White],
            Self::Kettle => &[Silver, Red, Black, White],
            Self::Pan => &[Black, Silver, Red],
            Self::Cup => &[White, Red, Blue, Yellow, Green],
            Self::Bottle => &[Green, Blue, Orange, White],
            Self::TrashCan => &[Gray, Black, White, Silver],
            Self::Towel => &[White, Blue, Pink, Green, Yellow, Red],
            Self::WashingMachine | Self::ClothesDryer => &[White, Silver],
            Self::LaundryBasket => &[White, Blue, Beige, Gray],
            Self::Door => &[White, Brown, DarkBrown],
            Self::Window => &[LightBlue],
            Self::Bench => &[Brown, Black, White],
            Self::CoatRack | Self::ShoeRack => &[Brown, Black, White],
        }
    }

    /// The plural used in counting questions ("chairs", "couches", "shelves").
    pub fn plural(self) -> String {
        let label = self.label();
        match self {
            Self::Shelf => "shelves".into(),
            _ if label.ends_with("ch") || label.ends_with("sh") => format!("{label}es"),
            _ => format!("{label}s"),
        }
    }
}

impl RoomType {
    /// What the room recipe can place (besides windows, which every room may get, and doors):
    /// the plausible contents questions draw absent targets and distractors from.
    pub fn contents(self) -> &'static [Category] {
        use Category::*;
        match self {
            Self::LivingRoom => &[
                Couch,
                Cushion,
                Picture,
                CoffeeTable,
                Rug,
                Cup,
                Book,
                Lamp,
                TvStand,
                Tv,
                Plant,
                Shelf,
                Vase,
                Chair,
                Clock,
            ],
            Self::Kitchen => &[
                Refrigerator,
                Stove,
                Pan,
                Kettle,
                Sink,
                Counter,
                Microwave,
                Cup,
                Bottle,
                Oven,
                Cabinet,
                TrashCan,
                Table,
                Chair,
                Clock,
            ],
            Self::DiningRoom => &[
                Table, Chair, Cup, Bottle, Vase, Cabinet, Plant, Picture, Lamp,
            ],
            Self::Bedroom => &[
                Bed, Pillow, Nightstand, Lamp, Rug, Wardrobe, Dresser, Vase, Book, Mirror,
                Backpack, Chair, Plant, Picture, Clock,
            ],
            Self::Bathroom => &[Toilet, Sink, Mirror, Bathtub, Towel, TrashCan, Cabinet, Rug],
            Self::Office => &[
                Desk,
                OfficeChair,
                Laptop,
                Monitor,
                Lamp,
                Book,
                Cup,
                Shelf,
                Plant,
                TrashCan,
                Backpack,
                Picture,
                Clock,
            ],
            Self::LaundryRoom => &[
                WashingMachine,
                ClothesDryer,
                LaundryBasket,
                Shelf,
                Towel,
                Bottle,
                Cabinet,
                TrashCan,
            ],
            Self::Hallway => &[Plant, CoatRack, Bench, ShoeRack, Rug, Mirror, Picture, Lamp],
        }
    }

    /// What the recipe places in every room of this type: "is there a bed in the bedroom?" has
    /// no uncertainty a question could test, so existence questions leave these out.
    pub fn staples(self) -> &'static [Category] {
        use Category::*;
        match self {
            Self::LivingRoom => &[Couch, Cushion],
            Self::Kitchen => &[Refrigerator, Stove, Sink, Counter],
            Self::DiningRoom => &[Table, Chair],
            Self::Bedroom => &[Bed, Pillow, Nightstand],
            Self::Bathroom => &[Toilet, Sink, Towel],
            Self::Office => &[Desk, OfficeChair],
            Self::LaundryRoom => &[WashingMachine],
            Self::Hallway => &[],
        }
    }
}

impl Category {
    /// The furniture a small object may rest on, as the recipes put it there (empty: it
    /// stands on the floor or hangs).
    pub fn rests_on(self) -> &'static [Category] {
        use Category::*;
        match self {
            Cushion => &[Couch],
            Pillow => &[Bed],
            Cup => &[CoffeeTable, Counter, Table, Desk],
            Book => &[CoffeeTable, Shelf, Dresser, Desk],
            Vase => &[Shelf, Table, Cabinet, Dresser],
            Bottle => &[Counter, Table, Shelf],
            Tv => &[TvStand],
            Pan => &[Stove],
            Kettle => &[Stove, Counter],
            Microwave => &[Counter],
            Lamp => &[Nightstand, Desk],
            Laptop | Monitor => &[Desk],
            Towel => &[Shelf],
            _ => &[],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn vocabulary_is_large_and_labels_round_trip() {
        assert!(Category::ALL.len() >= 40, "{}", Category::ALL.len());
        for &category in Category::ALL {
            assert_eq!(Category::from_label(category.label()), Some(category));
            assert!(!category.colours().is_empty());
        }
        for &colour in ColourName::ALL {
            assert_eq!(ColourName::from_label(colour.label()), Some(colour));
        }
        assert_eq!(Category::Couch.plural(), "couches");
        assert_eq!(Category::Shelf.plural(), "shelves");
        assert_eq!(Category::Chair.plural(), "chairs");
    }
}
