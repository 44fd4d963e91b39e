//! The model definition: what a mechanician writes down before deriving.
//!
//! Axes (Hand): inertial X right, Y forward, Z up; every body's axes are
//! parallel to these in the upright, straight-ahead configuration, with x to
//! the rider's right, y forward, z up. Positions in the definition are in that
//! upright configuration, measured from the rear contact point.
//!
//! Nothing here is a result of the thesis: the bodies, the steering axis, the
//! wheels (knife-edge discs of radius `a` spinning relative to their frame,
//! spin vector along `-x` for forward rolling), gravity, the generalized
//! coordinates with their sign conventions, and the rolling constraints in
//! their nonlinear form (A.3a-d).

use super::vector::{Mat3, Vec3};
use crate::engine::{Context, CoordId, ExprId, Scale};

/// Which rigid frame something is attached to.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Frame {
    /// Rear frame with rigid rider (and the rear wheel as if glued on).
    Rear,
    /// Front fork and handlebar (and the front wheel as if glued on).
    Front,
}

/// A rigid part: mass, mass centre (upright, from the rear contact) and the
/// inertia tensor about the mass centre in body axes (tensor components:
/// off-diagonals are `-integral(y z dm)`, not products of inertia).
#[derive(Clone, Debug)]
pub struct Part {
    /// Total mass.
    pub mass: ExprId,
    /// Mass centre in upright coordinates.
    pub mass_centre: Vec3,
    /// Inertia tensor about the mass centre.
    pub inertia: Mat3,
}

/// A knife-edge disc wheel spinning relative to its frame about the frame's x
/// axis. Its mass and diametral inertia are already in the frame's part (as
/// if glued on); the spin adds the kinetic energy of the relative rotation.
#[derive(Clone, Debug)]
pub struct Wheel {
    /// Frame carrying the axle.
    pub frame: Frame,
    /// Disc radius.
    pub radius: ExprId,
    /// Polar moment of inertia.
    pub polar_inertia: ExprId,
    /// Diametral moment of inertia (cancels: it is part of the frame's tensor).
    pub diametral_inertia: ExprId,
    /// Wheel centre in upright coordinates.
    pub centre: Vec3,
    /// Spin angle relative to the frame (positive rolling forward).
    pub spin: CoordId,
}

/// A gyrostat: constant internal angular momentum fixed in a frame.
#[derive(Clone, Debug)]
pub struct Gyrostat {
    /// Frame carrying it.
    pub frame: Frame,
    /// Angular momentum in body axes.
    pub momentum: Vec3,
}

/// The rolling constraint of one wheel in nonlinear form (A.3): the contact
/// point moves along the wheel's heading at the rolling speed `a * phi'`,
/// with no sideways slip. Written in the contact coordinates of that wheel.
#[derive(Clone, Debug)]
pub struct RollingConstraint {
    /// The wheel.
    pub frame: Frame,
    /// Contact position X, Y and heading of this wheel (generalized or auxiliary coordinates).
    pub contact: [CoordId; 3],
    /// Residuals that vanish: `X' + a phi' sin(theta)` and `Y' - a phi' cos(theta)`.
    pub residuals: [ExprId; 2],
    /// The text the residuals were written as.
    pub text: [String; 2],
}

/// The generalized and auxiliary coordinates (Hand's names and signs).
#[derive(Clone, Copy, Debug)]
pub struct Coordinates {
    /// Rear contact, lateral (positive right).
    pub x_r: CoordId,
    /// Rear contact, forward.
    pub y_r: CoordId,
    /// Heading of the rear frame (positive left).
    pub theta_r: CoordId,
    /// Lean of the rear frame (positive right).
    pub chi_r: CoordId,
    /// Steer about the steering axis (positive left).
    pub psi: CoordId,
    /// Rear wheel rotation (positive forward).
    pub phi_r: CoordId,
    /// Front wheel rotation (positive forward).
    pub phi_f: CoordId,
    /// Pitch of the rear frame about the rear axle (nose up): dependent,
    /// fixed by the front wheel touching the ground.
    pub pitch: CoordId,
    /// Front contact, lateral (auxiliary).
    pub x_f: CoordId,
    /// Front contact, forward (auxiliary).
    pub y_f: CoordId,
    /// Heading of the front wheel (auxiliary).
    pub theta_f: CoordId,
    /// Lean of the front wheel (auxiliary).
    pub chi_f: CoordId,
}

impl Coordinates {
    /// The seven generalized coordinates, in Hand's order of (3.9).
    pub fn generalized(&self) -> [CoordId; 7] {
        [
            self.y_r,
            self.phi_r,
            self.phi_f,
            self.x_r,
            self.theta_r,
            self.chi_r,
            self.psi,
        ]
    }
}

/// A modification of the basic model, derived from scratch.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Variant {
    /// A torque `-k_psi psi - c_psi psi'` between front and rear frames about the steering axis.
    SteerSpringDamper,
    /// A gyrostat of momentum `H_gf` about the front frame's lateral axis (sense of the front wheel spin).
    FrontGyrostat,
    /// A gyrostat of momentum `H_gr` about the rear frame's lateral axis (sense of the rear wheel spin).
    RearGyrostat,
}

impl Variant {
    /// All variants.
    pub const ALL: [Variant; 3] = [
        Variant::SteerSpringDamper,
        Variant::FrontGyrostat,
        Variant::RearGyrostat,
    ];

    /// The command-line name.
    pub fn name(self) -> &'static str {
        match self {
            Variant::SteerSpringDamper => "steer-spring-damper",
            Variant::FrontGyrostat => "front-gyrostat",
            Variant::RearGyrostat => "rear-gyrostat",
        }
    }

    /// Looks a variant up by its command-line name.
    pub fn from_name(name: &str) -> Option<Variant> {
        Variant::ALL.into_iter().find(|v| v.name() == name)
    }
}

/// The unknown contact forces on each wheel, inertial components
/// `(F, -D, G)`: `F` lateral, `D` backward, `G` the normal force.
#[derive(Clone, Copy, Debug)]
pub struct ContactForces {
    /// Lateral force (X), order 1.
    pub lateral: ExprId,
    /// Backward force (-Y), order 1.
    pub backward: ExprId,
    /// Normal force (Z), order 0.
    pub normal: ExprId,
}

/// The whole model definition.
#[derive(Clone, Debug)]
pub struct ModelDefinition {
    /// Which variant of the basic model, if any.
    pub variant: Option<Variant>,
    /// Coordinates.
    pub coords: Coordinates,
    /// Rear frame + rider + rear wheel.
    pub rear: Part,
    /// Front fork/handlebar + front wheel.
    pub front: Part,
    /// Rear wheel.
    pub rear_wheel: Wheel,
    /// Front wheel.
    pub front_wheel: Wheel,
    /// A point on the steering axis (upright coordinates).
    pub steer_point: Vec3,
    /// Unit vector up the steering axis (upright coordinates).
    pub steer_direction: Vec3,
    /// Gravitational acceleration (acting along -Z).
    pub gravity: ExprId,
    /// Gyrostats carried by the frames.
    pub gyrostats: Vec<Gyrostat>,
    /// Internal torques about the steering axis on the front frame (reacted by the rear), besides the rider's.
    pub steer_torques: Vec<ExprId>,
    /// Rider's steer torque `M_psi` (order 1).
    pub steer_torque: ExprId,
    /// Tipping torque about the rear frame's heading line `M_chi` (order 1).
    pub lean_torque: ExprId,
    /// Contact forces on the rear and front wheels.
    pub contact_forces: [ContactForces; 2],
    /// Nonlinear rolling constraints (A.3a-d).
    pub rolling: [RollingConstraint; 2],
    /// The scale of every coordinate for the series (small or steady).
    pub scales: Vec<(CoordId, Scale)>,
    /// Parameters that are small (order 1): the unknown lateral and
    /// longitudinal forces and the applied torques.
    pub small_parameters: Vec<ExprId>,
}

fn vec3(ctx: &mut Context, s: [&str; 3]) -> Vec3 {
    s.map(|t| ctx.parse(t).expect("model definition text parses"))
}

fn tensor(ctx: &mut Context, p: &str) -> Mat3 {
    let n = |a: &str| format!("{p}_{a}");
    let (xx, yy, yz, zz) = (n("xx"), n("yy"), n("yz"), n("zz"));
    [
        vec3(ctx, [&xx, "0", "0"]),
        vec3(ctx, ["0", &yy, &yz]),
        vec3(ctx, ["0", &yz, &zz]),
    ]
}

fn rolling(
    ctx: &mut Context,
    frame: Frame,
    x: &str,
    y: &str,
    theta: &str,
    a: &str,
    phi: &str,
) -> RollingConstraint {
    let text = [
        format!("{x}' + {a}*{phi}'*sin({theta})"),
        format!("{y}' - {a}*{phi}'*cos({theta})"),
    ];
    let residuals = [
        ctx.parse(&text[0]).expect("constraint text parses"),
        ctx.parse(&text[1]).expect("constraint text parses"),
    ];
    RollingConstraint {
        frame,
        contact: [ctx.coordinate(x), ctx.coordinate(y), ctx.coordinate(theta)],
        residuals,
        text,
    }
}

impl ModelDefinition {
    /// The basic bicycle of Hand's Chapter III, in the raw parameters
    /// `m_r l_r h_r R_* C_r a_r m_f l_f h_f F_* C_f a_f c_w c_f lambda g`
    /// (`l_f`, `h_f` locate the front mass centre from the front contact).
    pub fn basic(ctx: &mut Context) -> ModelDefinition {
        let c = |ctx: &mut Context, n: &str| ctx.coordinate(n);
        let coords = Coordinates {
            x_r: c(ctx, "X_r"),
            y_r: c(ctx, "Y_r"),
            theta_r: c(ctx, "theta_r"),
            chi_r: c(ctx, "chi_r"),
            psi: c(ctx, "psi"),
            phi_r: c(ctx, "phi_r"),
            phi_f: c(ctx, "phi_f"),
            pitch: c(ctx, "mu"),
            x_f: c(ctx, "X_f"),
            y_f: c(ctx, "Y_f"),
            theta_f: c(ctx, "theta_f"),
            chi_f: c(ctx, "chi_f"),
        };
        let rear = Part {
            mass: ctx.symbol("m_r"),
            mass_centre: vec3(ctx, ["0", "l_r", "h_r"]),
            inertia: tensor(ctx, "R"),
        };
        let front = Part {
            mass: ctx.symbol("m_f"),
            mass_centre: vec3(ctx, ["0", "c_w + l_f", "h_f"]),
            inertia: tensor(ctx, "F"),
        };
        let rear_wheel = Wheel {
            frame: Frame::Rear,
            radius: ctx.symbol("a_r"),
            polar_inertia: ctx.symbol("C_r"),
            diametral_inertia: ctx.symbol("A_r"),
            centre: vec3(ctx, ["0", "0", "a_r"]),
            spin: coords.phi_r,
        };
        let front_wheel = Wheel {
            frame: Frame::Front,
            radius: ctx.symbol("a_f"),
            polar_inertia: ctx.symbol("C_f"),
            diametral_inertia: ctx.symbol("A_f"),
            centre: vec3(ctx, ["0", "c_w", "a_f"]),
            spin: coords.phi_f,
        };
        // The steering axis passes at perpendicular distance c_f (the
        // mechanical trail) ahead of the front contact, tilted back by lambda.
        let steer_point = vec3(ctx, ["0", "c_w + c_f*cos(lambda)", "c_f*sin(lambda)"]);
        let steer_direction = vec3(ctx, ["0", "-sin(lambda)", "cos(lambda)"]);
        let force = |ctx: &mut Context, w: &str| ContactForces {
            lateral: ctx.symbol(&format!("F_{w}")),
            backward: ctx.symbol(&format!("D_{w}")),
            normal: ctx.symbol(&format!("G_{w}")),
        };
        let contact_forces = [force(ctx, "r"), force(ctx, "f")];
        let rolling = [
            rolling(ctx, Frame::Rear, "X_r", "Y_r", "theta_r", "a_r", "phi_r"),
            rolling(ctx, Frame::Front, "X_f", "Y_f", "theta_f", "a_f", "phi_f"),
        ];
        let scales = vec![
            (coords.x_r, Scale::Small),
            (coords.theta_r, Scale::Small),
            (coords.chi_r, Scale::Small),
            (coords.psi, Scale::Small),
            (coords.pitch, Scale::Small),
            (coords.x_f, Scale::Small),
            (coords.theta_f, Scale::Small),
            (coords.chi_f, Scale::Small),
            (coords.y_r, Scale::Steady),
            (coords.y_f, Scale::Steady),
            (coords.phi_r, Scale::Steady),
            (coords.phi_f, Scale::Steady),
        ];
        let steer_torque = ctx.symbol("M_psi");
        let lean_torque = ctx.symbol("M_chi");
        let mut small_parameters = vec![steer_torque, lean_torque];
        for f in &contact_forces {
            small_parameters.push(f.lateral);
            small_parameters.push(f.backward);
        }
        ModelDefinition {
            variant: None,
            coords,
            rear,
            front,
            rear_wheel,
            front_wheel,
            steer_point,
            steer_direction,
            gravity: ctx.symbol("g"),
            gyrostats: Vec::new(),
            steer_torques: Vec::new(),
            steer_torque,
            lean_torque,
            contact_forces,
            rolling,
            scales,
            small_parameters,
        }
    }

    /// The basic model changed by `variant`.
    pub fn with_variant(ctx: &mut Context, variant: Variant) -> ModelDefinition {
        let mut m = ModelDefinition::basic(ctx);
        m.variant = Some(variant);
        match variant {
            Variant::SteerSpringDamper => {
                let t = ctx.parse("-k_psi*psi - c_psi*psi'").expect("variant text parses");
                m.steer_torques.push(t);
            }
            Variant::FrontGyrostat | Variant::RearGyrostat => {
                let (frame, name) = if variant == Variant::FrontGyrostat {
                    (Frame::Front, "-H_gf")
                } else {
                    (Frame::Rear, "-H_gr")
                };
                let momentum = vec3(ctx, [name, "0", "0"]);
                m.gyrostats.push(Gyrostat { frame, momentum });
            }
        }
        m
    }

    /// The basic model or a variant of it.
    pub fn new(ctx: &mut Context, variant: Option<Variant>) -> ModelDefinition {
        match variant {
            None => ModelDefinition::basic(ctx),
            Some(v) => ModelDefinition::with_variant(ctx, v),
        }
    }
}
