//! Object templates: each category as a few boxes in its own frame, sized with some variety.
//!
//! Template frame: the footprint is centred on the origin, x runs along the object's width,
//! +y is its front (it faces into the room), z = 0 is the surface it stands on.

use glam::{Vec2, Vec3};
use rand::RngExt;
use rand_chacha::ChaCha8Rng;

use crate::catalog::{Category, ColourName};
use crate::house::{Box3, ObjectState, Part};

/// A flat area on top of (or inside) an object where smaller objects rest, template frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Surface {
    pub min: Vec2,
    pub max: Vec2,
    pub z: f32,
}

/// One category's geometry before placement.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Template {
    pub category: Category,
    pub colour: ColourName,
    pub state: Option<ObjectState>,
    pub parts: Vec<Part>,
    pub surfaces: Vec<Surface>,
}

impl Template {
    /// The box around all parts, template frame.
    pub(crate) fn bounds(&self) -> Box3 {
        self.parts
            .iter()
            .skip(1)
            .fold(self.parts[0].bounds, |b, p| b.union(&p.bounds))
    }
}

/// Scales a colour's brightness (darker trim, lighter highlights).
pub(crate) fn tint(rgb: [u8; 3], factor: f32) -> [u8; 3] {
    rgb.map(|c| (f32::from(c) * factor).clamp(0.0, 255.0) as u8)
}

const WOOD: [u8; 3] = [140, 96, 58];
const DARK: [u8; 3] = [40, 40, 44];
const STEEL: [u8; 3] = [170, 174, 180];
const PORCELAIN: [u8; 3] = [244, 244, 240];

/// Builds template parts; `b` adds a box from two corners.
struct Builder {
    parts: Vec<Part>,
}

impl Builder {
    fn new() -> Self {
        Self { parts: Vec::new() }
    }

    fn b(&mut self, min: [f32; 3], max: [f32; 3], rgb: [u8; 3]) -> &mut Self {
        self.parts.push(Part {
            bounds: Box3::from_corners(Vec3::from(min), Vec3::from(max)),
            rgb,
            emissive: false,
        });
        self
    }

    fn glow(&mut self, min: [f32; 3], max: [f32; 3], rgb: [u8; 3]) -> &mut Self {
        self.parts.push(Part {
            bounds: Box3::from_corners(Vec3::from(min), Vec3::from(max)),
            rgb,
            emissive: true,
        });
        self
    }

    /// Four legs under a top of half-size `hw` x `hd`, `h` high, `t` thick.
    fn legs(&mut self, hw: f32, hd: f32, h: f32, t: f32, rgb: [u8; 3]) -> &mut Self {
        for sx in [-1.0, 1.0] {
            for sy in [-1.0, 1.0] {
                let x = sx * (hw - t);
                let y = sy * (hd - t);
                self.b([x - t, y - t, 0.0], [x + t, y + t, h], rgb);
            }
        }
        self
    }
}

fn surface(hw: f32, hd: f32, z: f32) -> Surface {
    Surface {
        min: Vec2::new(-hw, -hd),
        max: Vec2::new(hw, hd),
        z,
    }
}

/// Which form of a category to build: most have one; a lamp and a towel also have a small one.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Size {
    Standard,
    /// A table lamp rather than a floor lamp; a folded towel rather than a hanging one.
    Small,
}

/// A template for `category` with a colour and state drawn from `rng`.
pub(crate) fn template(category: Category, size: Size, rng: &mut ChaCha8Rng) -> Template {
    let palette = category.colours();
    let colour = palette[rng.random_range(0..palette.len())];
    let state = match category {
        Category::Lamp | Category::Tv => Some(if rng.random_bool(0.5) {
            ObjectState::On
        } else {
            ObjectState::Off
        }),
        Category::Refrigerator => Some(if rng.random_bool(0.3) {
            ObjectState::Open
        } else {
            ObjectState::Closed
        }),
        Category::Cabinet => Some(if rng.random_bool(0.35) {
            ObjectState::Open
        } else {
            ObjectState::Closed
        }),
        _ => None,
    };
    let (parts, surfaces) = geometry(category, colour, state, size, rng);
    Template {
        category,
        colour,
        state,
        parts,
        surfaces,
    }
}

/// A door panel for an opening `width_m` wide; hinged at template x = -width/2.
pub(crate) fn door(colour: ColourName, open: bool, width_m: f32, wall_m: f32) -> Template {
    let rgb = colour.rgb();
    let (hw, t, h) = (width_m / 2.0, 0.02, 2.05);
    let mut g = Builder::new();
    if open {
        // Swung 90 degrees about the hinge, standing out of the wall into +y.
        let y0 = wall_m / 2.0;
        g.b([-hw, y0, 0.0], [-hw + 2.0 * t, y0 + width_m - 0.02, h], rgb)
            .b(
                [-hw + 2.0 * t, y0 + width_m - 0.15, 1.0],
                [-hw + 2.0 * t + 0.03, y0 + width_m - 0.11, 1.06],
                STEEL,
            );
    } else {
        // Raised panels on both faces so a closed door reads as a door against a pale wall.
        let panel = tint(rgb, 0.8);
        g.b([-hw, -t, 0.0], [hw, t, h], rgb)
            .b([hw - 0.15, t, 1.0], [hw - 0.11, t + 0.03, 1.06], STEEL)
            .b([hw - 0.15, -t - 0.03, 1.0], [hw - 0.11, -t, 1.06], STEEL);
        for (z0, z1) in [(0.15, 0.95), (1.15, 1.9)] {
            g.b([-hw + 0.12, t, z0], [hw - 0.12, t + 0.01, z1], panel)
                .b([-hw + 0.12, -t - 0.01, z0], [hw - 0.12, -t, z1], panel);
        }
    }
    Template {
        category: Category::Door,
        colour,
        state: Some(if open {
            ObjectState::Open
        } else {
            ObjectState::Closed
        }),
        parts: g.parts,
        surfaces: Vec::new(),
    }
}

#[allow(
    clippy::too_many_lines,
    reason = "one match arm per category keeps every shape in one place"
)]
fn geometry(
    category: Category,
    colour: ColourName,
    state: Option<ObjectState>,
    size: Size,
    rng: &mut ChaCha8Rng,
) -> (Vec<Part>, Vec<Surface>) {
    let c = colour.rgb();
    let on = state == Some(ObjectState::On);
    let open = state == Some(ObjectState::Open);
    let mut g = Builder::new();
    let mut tops = Vec::new();
    let mut r = |lo: f32, hi: f32| rng.random_range(lo..=hi);
    match category {
        Category::Bed => {
            let (hw, hd) = (r(0.7, 0.9), 1.0);
            let frame = if r(0.0, 1.0) < 0.5 {
                WOOD
            } else {
                tint(WOOD, 0.55)
            };
            g.b([-hw, -hd, 0.0], [hw, hd, 0.3], frame)
                .b(
                    [-hw + 0.03, -hd + 0.08, 0.3],
                    [hw - 0.03, hd - 0.03, 0.5],
                    PORCELAIN,
                )
                .b([-hw, -hd + 0.55, 0.3], [hw, hd, 0.55], c)
                .b([-hw, -hd, 0.0], [hw, -hd + 0.08, 1.05], frame);
            tops.push(Surface {
                min: Vec2::new(-hw + 0.08, -hd + 0.1),
                max: Vec2::new(hw - 0.08, -hd + 0.5),
                z: 0.5,
            });
        }
        Category::Pillow => {
            g.b([-0.25, -0.15, 0.0], [0.25, 0.15, 0.14], c);
        }
        Category::Cushion => {
            g.b([-0.2, -0.08, 0.0], [0.2, 0.08, 0.38], c);
        }
        Category::Nightstand => {
            let (hw, h) = (0.23, r(0.5, 0.6));
            g.b([-hw, -0.2, 0.0], [hw, 0.2, h], c)
                .b(
                    [-hw + 0.03, 0.2, h - 0.2],
                    [hw - 0.03, 0.21, h - 0.05],
                    tint(c, 0.7),
                )
                .b([-0.04, 0.21, h - 0.14], [0.04, 0.23, h - 0.11], STEEL);
            tops.push(surface(hw - 0.03, 0.17, h));
        }
        Category::Lamp => {
            let shade = if on { [255, 236, 170] } else { c };
            let (base, pole, sw, sh) = if size == Size::Small {
                (0.07, 0.28, 0.13, 0.2)
            } else {
                (0.15, 1.3, 0.21, 0.32)
            };
            g.b([-base, -base, 0.0], [base, base, 0.03], DARK).b(
                [-0.015, -0.015, 0.03],
                [0.015, 0.015, pole],
                DARK,
            );
            let (lo, hi) = ([-sw, -sw, pole], [sw, sw, pole + sh]);
            if on {
                g.glow(lo, hi, shade);
            } else {
                g.b(lo, hi, shade);
            }
        }
        Category::Wardrobe => {
            let (hw, h) = (r(0.5, 0.7), 2.0);
            g.b([-hw, -0.3, 0.0], [hw, 0.3, h], c)
                .b([-0.005, 0.3, 0.05], [0.005, 0.31, h - 0.05], tint(c, 0.5))
                .b([-0.08, 0.3, 1.0], [-0.05, 0.33, 1.2], STEEL)
                .b([0.05, 0.3, 1.0], [0.08, 0.33, 1.2], STEEL);
        }
        Category::Dresser => {
            let (hw, h) = (r(0.5, 0.6), 0.8);
            g.b([-hw, -0.25, 0.0], [hw, 0.25, h], c);
            for i in 0..3 {
                let z = 0.08 + i as f32 * 0.24;
                g.b(
                    [-hw + 0.04, 0.25, z],
                    [hw - 0.04, 0.26, z + 0.2],
                    tint(c, 0.8),
                )
                .b([-0.08, 0.26, z + 0.08], [0.08, 0.28, z + 0.11], STEEL);
            }
            tops.push(surface(hw - 0.05, 0.2, h));
        }
        Category::Mirror => {
            let (hw, h) = (r(0.25, 0.4), r(0.7, 0.9));
            g.b([-hw, -0.015, 0.0], [hw, 0.015, h], tint(WOOD, 0.6)).b(
                [-hw + 0.04, 0.015, 0.04],
                [hw - 0.04, 0.025, h - 0.04],
                [200, 218, 230],
            );
        }
        Category::Rug => {
            let (hw, hd) = (r(0.8, 1.2), r(0.6, 0.9));
            g.b([-hw, -hd, 0.0], [hw, hd, 0.01], c).b(
                [-hw + 0.15, -hd + 0.15, 0.01],
                [hw - 0.15, hd - 0.15, 0.012],
                tint(c, 1.3),
            );
        }
        Category::Picture => {
            let (hw, h) = (r(0.25, 0.45), r(0.4, 0.65));
            g.b([-hw, -0.015, 0.0], [hw, 0.015, h], DARK)
                .b([-hw + 0.04, 0.015, 0.04], [hw - 0.04, 0.022, h - 0.04], c)
                .b(
                    [-hw * 0.4, 0.022, h * 0.3],
                    [hw * 0.5, 0.026, h * 0.7],
                    tint(c, 1.6),
                );
        }
        Category::Clock => {
            g.b([-0.16, -0.02, 0.0], [0.16, 0.02, 0.32], c)
                .b([-0.12, 0.02, 0.04], [0.12, 0.025, 0.28], PORCELAIN)
                .b([-0.01, 0.025, 0.16], [0.01, 0.03, 0.26], DARK)
                .b([0.0, 0.025, 0.15], [0.09, 0.03, 0.17], DARK);
        }
        Category::Backpack => {
            g.b([-0.15, -0.1, 0.0], [0.15, 0.1, 0.45], c).b(
                [-0.1, 0.1, 0.05],
                [0.1, 0.15, 0.25],
                tint(c, 0.7),
            );
        }
        Category::Couch => {
            let (hw, hd) = (r(0.9, 1.2), 0.45);
            g.b([-hw, -hd, 0.0], [hw, hd, 0.42], c)
                .b([-hw, -hd, 0.42], [hw, -hd + 0.2, 0.85], tint(c, 0.85))
                .b([-hw, -hd, 0.42], [-hw + 0.18, hd, 0.65], tint(c, 0.9))
                .b([hw - 0.18, -hd, 0.42], [hw, hd, 0.65], tint(c, 0.9));
            tops.push(Surface {
                min: Vec2::new(-hw + 0.2, -hd + 0.2),
                max: Vec2::new(hw - 0.2, -hd + 0.4),
                z: 0.42,
            });
        }
        Category::CoffeeTable => {
            let (hw, hd, h) = (r(0.5, 0.6), 0.3, 0.45);
            g.b([-hw, -hd, h - 0.04], [hw, hd, h], c)
                .legs(hw, hd, h - 0.04, 0.025, tint(c, 0.7));
            tops.push(surface(hw - 0.05, hd - 0.05, h));
        }
        Category::Tv => {
            let (hw, h) = (r(0.5, 0.65), r(0.6, 0.75));
            g.b([-hw, -0.04, 0.05], [hw, 0.04, 0.05 + h], c).b(
                [-0.15, -0.1, 0.0],
                [0.15, 0.1, 0.05],
                DARK,
            );
            let (lo, hi) = ([-hw + 0.03, 0.04, 0.08], [hw - 0.03, 0.045, 0.02 + h]);
            if on {
                let mid = [hw - 0.03, 0.046, 0.02 + h * 0.55];
                g.glow(lo, mid, [90, 190, 110]).glow(
                    [-hw + 0.03, 0.04, 0.02 + h * 0.55],
                    hi,
                    [120, 190, 250],
                );
            } else {
                g.b(lo, hi, [16, 16, 20]);
            }
        }
        Category::TvStand => {
            let (hw, h) = (r(0.6, 0.8), 0.5);
            g.b([-hw, -0.22, 0.0], [hw, 0.22, h], c).b(
                [-hw + 0.05, 0.22, 0.05],
                [hw - 0.05, 0.23, h - 0.05],
                tint(c, 0.6),
            );
            tops.push(surface(0.05, 0.02, h));
        }
        Category::Plant => {
            let pot = if r(0.0, 1.0) < 0.5 {
                [176, 92, 56]
            } else {
                PORCELAIN
            };
            let s = r(0.8, 1.2);
            g.b([-0.15, -0.15, 0.0], [0.15, 0.15, 0.3], pot)
                .b(
                    [-0.27 * s, -0.27 * s, 0.3],
                    [0.27 * s, 0.27 * s, 0.3 + 0.55 * s],
                    c,
                )
                .b(
                    [-0.16 * s, -0.16 * s, 0.3 + 0.55 * s],
                    [0.16 * s, 0.16 * s, 0.3 + 0.8 * s],
                    tint(c, 1.2),
                );
        }
        Category::Shelf => {
            let (hw, hd, h) = (r(0.4, 0.6), 0.18, 1.8);
            g.b([-hw, -hd, 0.0], [-hw + 0.03, hd, h], c)
                .b([hw - 0.03, -hd, 0.0], [hw, hd, h], c)
                .b([-hw, -hd, 0.0], [hw, -hd + 0.02, h], tint(c, 0.75));
            for i in 0..5 {
                let z = i as f32 * 0.44;
                g.b([-hw, -hd, z], [hw, hd, z + 0.03], c);
                if i < 4 {
                    tops.push(Surface {
                        min: Vec2::new(-hw + 0.05, -hd + 0.04),
                        max: Vec2::new(hw - 0.05, hd - 0.02),
                        z: z + 0.03,
                    });
                }
            }
        }
        Category::Book => {
            let (hw, h) = (r(0.02, 0.035), r(0.2, 0.3));
            g.b([-hw, -0.1, 0.0], [hw, 0.1, h], c);
        }
        Category::Table => {
            let (hw, hd, h) = (r(0.7, 1.0), r(0.4, 0.5), 0.76);
            g.b([-hw, -hd, h - 0.05], [hw, hd, h], c)
                .legs(hw, hd, h - 0.05, 0.03, tint(c, 0.75));
            tops.push(surface(hw - 0.08, hd - 0.08, h));
        }
        Category::Chair => {
            let leg = tint(c, 0.7);
            g.b([-0.22, -0.22, 0.42], [0.22, 0.22, 0.47], c)
                .legs(0.22, 0.22, 0.42, 0.02, leg)
                .b([-0.22, -0.22, 0.47], [0.22, -0.18, 0.92], c);
        }
        Category::Vase => {
            g.b([-0.07, -0.07, 0.0], [0.07, 0.07, 0.28], c).b(
                [-0.04, -0.04, 0.28],
                [0.04, 0.04, 0.34],
                tint(c, 0.8),
            );
        }
        Category::Refrigerator => {
            let (hw, hd, h) = (0.38, 0.35, 1.8);
            if open {
                let inside = [236, 242, 246];
                g.b([-hw, -hd, 0.0], [hw, -hd + 0.05, h], c)
                    .b([-hw, -hd, 0.0], [-hw + 0.05, hd, h], c)
                    .b([hw - 0.05, -hd, 0.0], [hw, hd, h], c)
                    .b([-hw, -hd, 0.0], [hw, hd, 0.08], c)
                    .b([-hw, -hd, h - 0.05], [hw, hd, h], c)
                    .glow(
                        [-hw + 0.05, -hd + 0.05, 0.08],
                        [hw - 0.05, -hd + 0.06, h - 0.05],
                        inside,
                    );
                for z in [0.5, 0.9, 1.3] {
                    g.b(
                        [-hw + 0.05, -hd + 0.06, z],
                        [hw - 0.05, hd - 0.05, z + 0.02],
                        PORCELAIN,
                    );
                }
                // The door swung open about its right-hand hinge.
                g.b([hw - 0.06, hd, 0.0], [hw, hd + 2.0 * hw, h], c);
            } else {
                g.b([-hw, -hd, 0.0], [hw, hd, h], c)
                    .b(
                        [-hw + 0.02, hd, 1.2],
                        [hw - 0.02, hd + 0.005, 1.21],
                        tint(c, 0.6),
                    )
                    .b([-hw + 0.06, hd, 0.8], [-hw + 0.09, hd + 0.04, 1.5], STEEL);
            }
        }
        Category::Stove => {
            let (hw, h) = (r(0.3, 0.38), 0.9);
            g.b([-hw, -0.3, 0.0], [hw, 0.3, h], c)
                .b([-hw, -0.3, h], [hw, 0.3, h + 0.02], DARK)
                .b(
                    [-hw + 0.06, 0.3, 0.15],
                    [hw - 0.06, 0.31, 0.6],
                    [60, 60, 66],
                )
                .b([-hw + 0.06, 0.3, 0.65], [hw - 0.06, 0.33, 0.68], STEEL);
            for sx in [-0.5, 0.5] {
                for sy in [-0.5, 0.5] {
                    let (x, y) = (sx * hw, sy * 0.3);
                    g.b(
                        [x - 0.08, y - 0.08, h + 0.02],
                        [x + 0.08, y + 0.08, h + 0.025],
                        [90, 90, 96],
                    );
                }
            }
            tops.push(surface(hw - 0.05, 0.25, h + 0.025));
        }
        Category::Oven => {
            g.b([-0.3, -0.3, 0.0], [0.3, 0.3, 1.5], c)
                .b([-0.24, 0.3, 0.6], [0.24, 0.31, 1.05], [36, 36, 42])
                .b([-0.22, 0.3, 1.1], [0.22, 0.33, 1.13], STEEL)
                .b([-0.24, 0.3, 1.2], [0.24, 0.31, 1.4], tint(c, 0.8));
        }
        Category::Microwave => {
            g.b([-0.25, -0.18, 0.0], [0.25, 0.18, 0.3], c)
                .b([-0.22, 0.18, 0.04], [0.08, 0.19, 0.26], [30, 30, 34])
                .b([0.12, 0.18, 0.05], [0.22, 0.19, 0.25], tint(c, 0.75));
        }
        Category::Counter => {
            let (hw, h) = (r(0.6, 1.1), 0.9);
            let body = if r(0.0, 1.0) < 0.5 { PORCELAIN } else { WOOD };
            g.b([-hw, -0.3, 0.0], [hw, 0.28, h - 0.04], body)
                .b([-hw, -0.3, h - 0.04], [hw, 0.3, h], c)
                .b(
                    [-hw + 0.02, 0.28, 0.1],
                    [hw - 0.02, 0.285, h - 0.08],
                    tint(body, 0.85),
                );
            tops.push(surface(hw - 0.05, 0.24, h));
        }
        Category::Sink => {
            let (hw, h) = (r(0.3, 0.4), 0.85);
            let body = if r(0.0, 1.0) < 0.5 { WOOD } else { PORCELAIN };
            g.b([-hw, -0.25, 0.0], [hw, 0.25, h - 0.1], body)
                .b([-hw, -0.25, h - 0.1], [hw, 0.25, h], c)
                .b(
                    [-hw + 0.06, -0.15, h - 0.02],
                    [hw - 0.06, 0.2, h + 0.001],
                    [150, 160, 170],
                )
                .b([-0.02, -0.22, h], [0.02, -0.12, h + 0.2], STEEL)
                .b([-0.02, -0.16, h + 0.16], [0.02, -0.05, h + 0.2], STEEL);
        }
        Category::Kettle => {
            g.b([-0.09, -0.08, 0.0], [0.09, 0.08, 0.2], c)
                .b([-0.03, 0.08, 0.1], [0.03, 0.14, 0.13], c)
                .b([-0.02, -0.12, 0.17], [0.02, 0.12, 0.22], DARK);
        }
        Category::Pan => {
            g.b([-0.14, -0.14, 0.0], [0.14, 0.14, 0.05], c).b(
                [0.14, -0.02, 0.03],
                [0.34, 0.02, 0.05],
                DARK,
            );
        }
        Category::Cup => {
            g.b([-0.045, -0.045, 0.0], [0.045, 0.045, 0.11], c);
        }
        Category::Bottle => {
            g.b([-0.04, -0.04, 0.0], [0.04, 0.04, 0.22], c).b(
                [-0.015, -0.015, 0.22],
                [0.015, 0.015, 0.3],
                tint(c, 0.7),
            );
        }
        Category::Cabinet => {
            let (hw, hd, h) = (r(0.4, 0.6), 0.22, r(0.85, 1.0));
            if open {
                let inside = tint(c, 0.55);
                g.b([-hw, -hd, 0.0], [hw, -hd + 0.02, h], inside)
                    .b([-hw, -hd, 0.0], [-hw + 0.02, hd, h], c)
                    .b([hw - 0.02, -hd, 0.0], [hw, hd, h], c)
                    .b([-hw, -hd, 0.0], [hw, hd, 0.04], c)
                    .b([-hw, -hd, h - 0.03], [hw, hd, h], c)
                    .b(
                        [-hw + 0.02, -hd + 0.02, h * 0.5],
                        [hw - 0.02, hd, h * 0.5 + 0.02],
                        c,
                    )
                    .b(
                        [-hw, hd, 0.02],
                        [-hw + 0.02, hd + hw, h - 0.02],
                        tint(c, 0.9),
                    )
                    .b([hw - 0.02, hd, 0.02], [hw, hd + hw, h - 0.02], tint(c, 0.9));
            } else {
                g.b([-hw, -hd, 0.0], [hw, hd, h], c)
                    .b(
                        [-0.005, hd, 0.03],
                        [0.005, hd + 0.005, h - 0.03],
                        tint(c, 0.5),
                    )
                    .b([-0.06, hd, h - 0.25], [-0.04, hd + 0.03, h - 0.1], STEEL)
                    .b([0.04, hd, h - 0.25], [0.06, hd + 0.03, h - 0.1], STEEL);
            }
            tops.push(surface(hw - 0.05, hd - 0.04, h));
        }
        Category::TrashCan => {
            g.b([-0.15, -0.15, 0.0], [0.15, 0.15, 0.48], c).b(
                [-0.16, -0.16, 0.48],
                [0.16, 0.16, 0.52],
                tint(c, 0.6),
            );
        }
        Category::Toilet => {
            g.b([-0.2, -0.35, 0.4], [0.2, -0.15, 0.8], c)
                .b([-0.17, -0.2, 0.0], [0.17, 0.3, 0.38], c)
                .b([-0.19, -0.2, 0.38], [0.19, 0.33, 0.42], tint(c, 0.92))
                .b([-0.05, -0.16, 0.7], [0.05, -0.15, 0.72], STEEL);
        }
        Category::Bathtub => {
            let (hw, hd, h, t) = (r(0.78, 0.85), 0.38, 0.55, 0.08);
            g.b([-hw, -hd, 0.0], [hw, hd, 0.12], c)
                .b([-hw, -hd, 0.0], [hw, -hd + t, h], c)
                .b([-hw, hd - t, 0.0], [hw, hd, h], c)
                .b([-hw, -hd, 0.0], [-hw + t, hd, h], c)
                .b([hw - t, -hd, 0.0], [hw, hd, h], c)
                .b(
                    [-hw + t, -hd + t, 0.12],
                    [hw - t, hd - t, 0.13],
                    [200, 216, 228],
                );
        }
        Category::Towel => {
            if size == Size::Small {
                g.b([-0.15, -0.12, 0.0], [0.15, 0.12, 0.08], c);
            } else {
                g.b([-0.25, -0.01, 0.62], [0.25, 0.03, 0.66], STEEL).b(
                    [-0.2, 0.0, 0.0],
                    [0.2, 0.05, 0.64],
                    c,
                );
            }
        }
        Category::WashingMachine | Category::ClothesDryer => {
            let glass = if category == Category::WashingMachine {
                [70, 90, 120]
            } else {
                [40, 40, 44]
            };
            g.b([-0.3, -0.3, 0.0], [0.3, 0.3, 0.85], c)
                .b([-0.2, 0.3, 0.18], [0.2, 0.31, 0.58], STEEL)
                .b([-0.14, 0.31, 0.24], [0.14, 0.32, 0.52], glass)
                .b([-0.3, 0.3, 0.7], [0.3, 0.31, 0.83], tint(c, 0.8));
            tops.push(surface(0.25, 0.25, 0.85));
        }
        Category::LaundryBasket => {
            g.b([-0.25, -0.18, 0.0], [0.25, 0.18, 0.45], c).b(
                [-0.22, -0.15, 0.45],
                [0.2, 0.14, 0.5],
                [190, 70, 90],
            );
        }
        Category::Desk => {
            let (hw, hd, h) = (r(0.6, 0.8), 0.35, 0.75);
            g.b([-hw, -hd, h - 0.04], [hw, hd, h], c)
                .b([-hw, -hd, 0.0], [-hw + 0.04, hd, h - 0.04], tint(c, 0.8))
                .b([hw - 0.04, -hd, 0.0], [hw, hd, h - 0.04], tint(c, 0.8))
                .b([-hw, -hd, 0.3], [hw, -hd + 0.03, h - 0.04], tint(c, 0.7));
            tops.push(surface(hw - 0.08, hd - 0.06, h));
        }
        Category::OfficeChair => {
            g.b([-0.28, -0.28, 0.0], [0.28, 0.28, 0.06], DARK)
                .b([-0.03, -0.03, 0.06], [0.03, 0.03, 0.45], DARK)
                .b([-0.25, -0.25, 0.45], [0.25, 0.25, 0.53], c)
                .b([-0.23, -0.27, 0.58], [0.23, -0.2, 1.05], c);
        }
        Category::Laptop => {
            g.b([-0.17, -0.12, 0.0], [0.17, 0.12, 0.02], c)
                .b([-0.17, -0.13, 0.02], [0.17, -0.11, 0.24], c)
                .b([-0.15, -0.11, 0.04], [0.15, -0.105, 0.22], [60, 90, 140]);
        }
        Category::Monitor => {
            g.b([-0.1, -0.08, 0.0], [0.1, 0.08, 0.02], DARK)
                .b([-0.02, -0.04, 0.02], [0.02, 0.0, 0.12], DARK)
                .b([-0.3, -0.03, 0.12], [0.3, 0.0, 0.48], c)
                .b([-0.28, 0.0, 0.14], [0.28, 0.005, 0.46], [40, 70, 120]);
        }
        Category::Window => {
            let (hw, h) = (r(0.5, 0.7), 1.1);
            let glass = c.map(|v| v.saturating_add(10));
            g.b([-hw, 0.0, 0.0], [hw, 0.02, h], PORCELAIN)
                .glow([-hw + 0.05, 0.02, 0.05], [-0.02, 0.025, h - 0.05], glass)
                .glow([0.02, 0.02, 0.05], [hw - 0.05, 0.025, h - 0.05], glass);
        }
        Category::Bench => {
            g.b([-0.6, -0.2, 0.4], [0.6, 0.2, 0.45], c)
                .b([-0.58, -0.18, 0.0], [-0.52, 0.18, 0.4], tint(c, 0.7))
                .b([0.52, -0.18, 0.0], [0.58, 0.18, 0.4], tint(c, 0.7));
            tops.push(surface(0.5, 0.15, 0.45));
        }
        Category::CoatRack => {
            let coat = [[150, 40, 40], [40, 60, 120], [60, 60, 60]][r(0.0, 2.99) as usize];
            g.b([-0.2, -0.2, 0.0], [0.2, 0.2, 0.04], c)
                .b([-0.025, -0.025, 0.04], [0.025, 0.025, 1.8], c)
                .b([-0.2, -0.02, 1.65], [0.2, 0.02, 1.68], c)
                .b([0.04, -0.12, 0.8], [0.2, 0.12, 1.62], coat);
        }
        Category::ShoeRack => {
            g.b([-0.4, -0.15, 0.0], [-0.37, 0.15, 0.5], c)
                .b([0.37, -0.15, 0.0], [0.4, 0.15, 0.5], c)
                .b([-0.4, -0.15, 0.1], [0.4, 0.15, 0.12], c)
                .b([-0.4, -0.15, 0.36], [0.4, 0.15, 0.38], c);
            for i in 0..3 {
                let x = -0.3 + i as f32 * 0.22;
                g.b([x, -0.12, 0.12], [x + 0.16, 0.12, 0.2], DARK).b(
                    [x, -0.12, 0.38],
                    [x + 0.16, 0.12, 0.45],
                    [150, 60, 40],
                );
            }
        }
        Category::Door => {
            // Doors are built by `door`, fitted to their opening.
            return (door(colour, open, 0.9, 0.1).parts, Vec::new());
        }
    }
    (g.parts, tops)
}
