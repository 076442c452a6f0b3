//! Units with their SI base unit (FMI 2.0 section 2.2.2, FMI 3.0 section 2.4.3).

/// A unit: its name and its SI base unit (FMI 2.0 section 2.2.2: a value v in this unit
/// is factor * v + offset in the base unit kg^kg m^m s^s A^A K^K mol^mol cd^cd rad^rad).
/// Built with const methods, so a model defines the units it needs in its own crate:
/// `Unit::new("N.m").kg(1).m(2).s(-2)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unit {
    pub name: &'static str,
    pub base: BaseUnit,
}

/// The exponents of the SI base units (0: absent), with factor and offset.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BaseUnit {
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub a: i32,
    pub k: i32,
    pub mol: i32,
    pub cd: i32,
    pub rad: i32,
    pub factor: f64,
    pub offset: f64,
}

impl BaseUnit {
    /// The dimensionless base unit 1.
    pub const ONE: BaseUnit = BaseUnit {
        kg: 0,
        m: 0,
        s: 0,
        a: 0,
        k: 0,
        mol: 0,
        cd: 0,
        rad: 0,
        factor: 1.0,
        offset: 0.0,
    };
}

impl Unit {
    /// A unit named `name`, dimensionless until exponents are given.
    pub const fn new(name: &'static str) -> Unit {
        Unit {
            name,
            base: BaseUnit::ONE,
        }
    }
    pub const fn kg(mut self, e: i32) -> Unit {
        self.base.kg = e;
        self
    }
    pub const fn m(mut self, e: i32) -> Unit {
        self.base.m = e;
        self
    }
    pub const fn s(mut self, e: i32) -> Unit {
        self.base.s = e;
        self
    }
    pub const fn ampere(mut self, e: i32) -> Unit {
        self.base.a = e;
        self
    }
    pub const fn kelvin(mut self, e: i32) -> Unit {
        self.base.k = e;
        self
    }
    pub const fn mol(mut self, e: i32) -> Unit {
        self.base.mol = e;
        self
    }
    pub const fn cd(mut self, e: i32) -> Unit {
        self.base.cd = e;
        self
    }
    pub const fn rad(mut self, e: i32) -> Unit {
        self.base.rad = e;
        self
    }
    /// value in the base unit = factor * value + offset.
    pub const fn scaled(mut self, factor: f64, offset: f64) -> Unit {
        self.base.factor = factor;
        self.base.offset = offset;
        self
    }
}
