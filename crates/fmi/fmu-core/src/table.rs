//! Declaring a variable table: the [`Table`] hands out value references as variables
//! are declared, and collects the units they use.

use crate::variables::{BooleanVariable, IntegerVariable, Unit, VarKind, Variable};

/// Common SI units, for convenience: a model may define any other with [`Unit::new`] in
/// its own crate.
pub mod units {
    use crate::variables::Unit;
    /// Angle.
    pub const RAD: Unit = Unit::new("rad").rad(1);
    /// Angular velocity.
    pub const RAD_PER_S: Unit = Unit::new("rad/s").rad(1).s(-1);
    /// Frequency.
    pub const PER_S: Unit = Unit::new("1/s").s(-1);
    /// Time.
    pub const S: Unit = Unit::new("s").s(1);
    /// Length.
    pub const M: Unit = Unit::new("m").m(1);
    /// Velocity.
    pub const M_PER_S: Unit = Unit::new("m/s").m(1).s(-1);
    /// Mass.
    pub const KG: Unit = Unit::new("kg").kg(1);
    /// Moment of inertia.
    pub const KG_M2: Unit = Unit::new("kg.m2").kg(1).m(2);
    /// Force.
    pub const N: Unit = Unit::new("N").kg(1).m(1).s(-2);
    /// Torque.
    pub const N_M: Unit = Unit::new("N.m").kg(1).m(2).s(-2);
    /// Stiffness.
    pub const N_PER_M: Unit = Unit::new("N/m").kg(1).s(-2);
    /// Acceleration.
    pub const M_PER_S2: Unit = Unit::new("m/s2").m(1).s(-2);
    /// Angular acceleration.
    pub const RAD_PER_S2: Unit = Unit::new("rad/s2").rad(1).s(-2);
    /// Rate of change of a force.
    pub const N_PER_S: Unit = Unit::new("N/s").kg(1).m(1).s(-3);

    /// The unit of the time derivative of a quantity in `u`, for the units above.
    pub fn per_second(u: Unit) -> Option<Unit> {
        [
            (RAD, RAD_PER_S),
            (RAD_PER_S, RAD_PER_S2),
            (M, M_PER_S),
            (M_PER_S, M_PER_S2),
            (N, N_PER_S),
        ]
        .into_iter()
        .find(|(of, _)| of.name == u.name)
        .map(|(_, d)| d)
    }
}

/// A block of `N` continuous states: their value references and where they sit in the
/// state vector.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StateBlock<const N: usize> {
    pub vrs: [RealRef; N],
    /// The index of the first state of the block in the state vector.
    pub start: usize,
}

impl<const N: usize> StateBlock<N> {
    /// The block's indices in the state vector.
    pub fn range(&self) -> core::ops::Range<usize> {
        self.start..self.start + N
    }
    /// `Err` unless the block sits at `range`, the offsets the model's equations use.
    pub fn check(&self, what: &str, range: core::ops::Range<usize>) -> Result<(), String> {
        if self.range() == range {
            Ok(())
        } else {
            Err(format!(
                "internal error: the states {what} are declared at {:?}, but the equations use {range:?}",
                self.range()
            ))
        }
    }
}

/// The value reference of a Real, as the [`Table`] handed it out. FMI 2.0 numbers value
/// references per type (a Real 0 and an Integer 0 coexist), so a model holds each as its
/// type: [`crate::Values`] and [`crate::Point`] read a Real only by a `RealRef`, and a
/// bare number cannot reach the wrong type's reader. The C boundary takes raw numbers
/// and checks them.
///
/// ```compile_fail
/// // An Integer's reference does not read a Real.
/// let mut t = fmu_core::Table::new();
/// let n = t.add(fmu_core::Variable::int_parameter("n", 1, 0, 3, ""));
/// fmu_core::Values::default().r(n);
/// ```
///
/// ```
/// let mut t = fmu_core::Table::new();
/// let n = t.add(fmu_core::Variable::int_parameter("n", 1, 0, 3, ""));
/// assert_eq!(fmu_core::Values::default().i(n), 0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[repr(transparent)]
pub struct RealRef(u32);

/// The value reference of an Integer (see [`RealRef`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[repr(transparent)]
pub struct IntegerRef(u32);

/// The value reference of a Boolean (see [`RealRef`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[repr(transparent)]
pub struct BooleanRef(u32);

macro_rules! raw_number {
    ($($t:ident),*) => {$(
        impl $t {
            /// The number the C interface uses (within this type's numbering).
            pub const fn vr(self) -> u32 {
                self.0
            }
            /// The reference of the number `vr` of this type, for the layer's own use:
            /// the layer reads variables by the numbers an importer passes.
            #[allow(dead_code)] // the layer reads Integers and Booleans by their numbers
            pub(crate) const fn of(vr: u32) -> Self {
                $t(vr)
            }
            /// The numbers of `refs`, as the C interface takes an array of them (no copy).
            pub fn numbers(refs: &[Self]) -> &[u32] {
                // SAFETY: the type is a `repr(transparent)` u32, so a slice of it has the
                // layout of a slice of u32 of the same length.
                unsafe { core::slice::from_raw_parts(refs.as_ptr().cast::<u32>(), refs.len()) }
            }
        }
    )*};
}
raw_number!(RealRef, IntegerRef, BooleanRef);

/// A variable being declared and the kind of reference the table hands out for it:
/// [`Variable`] (every Real constructor) gives a [`RealRef`], [`IntegerVariable`] an
/// [`IntegerRef`], [`BooleanVariable`] a [`BooleanRef`].
pub trait Declared {
    type Ref: Copy;
    /// The kind a variable declared this way must have: 0 Real, 1 Integer, 2 Boolean.
    const KIND: usize;
    fn into_variable(self) -> Variable;
    fn reference(vr: u32) -> Self::Ref;
}

impl Declared for Variable {
    type Ref = RealRef;
    const KIND: usize = 0;
    fn into_variable(self) -> Variable {
        self
    }
    fn reference(vr: u32) -> RealRef {
        RealRef(vr)
    }
}

impl Declared for IntegerVariable {
    type Ref = IntegerRef;
    const KIND: usize = 1;
    fn into_variable(self) -> Variable {
        self.0
    }
    fn reference(vr: u32) -> IntegerRef {
        IntegerRef(vr)
    }
}

impl Declared for BooleanVariable {
    type Ref = BooleanRef;
    const KIND: usize = 2;
    fn into_variable(self) -> Variable {
        self.0
    }
    fn reference(vr: u32) -> BooleanRef {
        BooleanRef(vr)
    }
}

/// The value reference of a variable not yet in a [`Table`].
pub(crate) const UNASSIGNED: u32 = u32::MAX;

/// The variable table under construction: it hands out each variable's value reference
/// as the variable is declared (contiguous from 0 per type, in declaration order), so no
/// model numbers its variables by hand.
#[derive(Debug, Default)]
pub struct Table {
    variables: Vec<Variable>,
    /// The next value reference of Real, Integer, Boolean.
    next: [u32; 3],
}

impl Table {
    pub fn new() -> Self {
        Self::default()
    }
    /// Declare one variable; its value reference, typed by the variable's kind.
    pub fn add<D: Declared>(&mut self, d: D) -> D::Ref {
        D::reference(self.push(d.into_variable(), D::KIND))
    }
    /// Number `v` within its type and keep it. A [`Variable`] whose kind is not the one
    /// its reference says (its fields are public) keeps no number, which
    /// [`crate::variables::ModelInfo::validate`] refuses by name.
    fn push(&mut self, mut v: Variable, kind: usize) -> u32 {
        let slot = match v.kind {
            VarKind::Real { .. } => 0,
            VarKind::Integer { .. } => 1,
            VarKind::Boolean { .. } => 2,
        };
        let vr = match self.next.get_mut(slot) {
            Some(n) if slot == kind => {
                *n += 1;
                *n - 1
            }
            _ => UNASSIGNED,
        };
        v.vr = vr;
        self.variables.push(v);
        vr
    }
    /// Declare `N` variables of one kind, `declare(i)` the i-th; their value references.
    pub fn array<D: Declared, const N: usize>(
        &mut self,
        mut declare: impl FnMut(usize) -> D,
    ) -> [D::Ref; N] {
        core::array::from_fn(|i| self.add(declare(i)))
    }
    /// The declared Real with value reference `vr`.
    fn real_mut(&mut self, vr: u32) -> Option<&mut Variable> {
        self.variables
            .iter_mut()
            .find(|v| v.is_real() && v.vr == vr)
    }
    /// Declare the derivative of the Real state `state`, named "der(<state>)" per the
    /// structured naming convention, described as its derivative; its value reference.
    /// Its unit is the state's per second, where [`units::per_second`] knows it.
    pub fn derivative(&mut self, state: RealRef) -> RealRef {
        let (name, unit) = self.real_mut(state.vr()).map_or_else(
            || (format!("state {}", state.vr()), None),
            |v| {
                let unit = match v.kind {
                    VarKind::Real { unit, .. } => unit.and_then(units::per_second),
                    _ => None,
                };
                (v.name.clone(), unit)
            },
        );
        let d = Variable::derivative(
            format!("der({name})"),
            state,
            &format!("derivative of {name}"),
        );
        self.add(match unit {
            Some(u) => d.unit(u),
            None => d,
        })
    }
    /// Declare the Reals `states` as continuous states, in this order, with their
    /// derivatives: the block of the state vector they occupy, which the model checks
    /// against the offsets its equations use.
    pub fn states<const N: usize>(&mut self, states: [RealRef; N]) -> StateBlock<N> {
        let start = (self.variables.iter())
            .filter(|v| v.derivative_of().is_some())
            .count();
        for s in states {
            self.derivative(s);
        }
        StateBlock { vrs: states, start }
    }
    /// Declare that the output `output` (a Real) depends directly on the inputs `inputs`,
    /// for an output declared before them.
    pub fn depends_on(&mut self, output: RealRef, inputs: &[RealRef]) {
        if let Some(v) = self.real_mut(output.vr()) {
            v.depends_on_inputs.extend(inputs.iter().map(|r| r.vr()));
        }
    }
    /// The variables and the units they use, in order of first use.
    pub fn finish(self) -> (Vec<Variable>, Vec<Unit>) {
        let mut units: Vec<Unit> = Vec::new();
        for v in &self.variables {
            if let VarKind::Real { unit: Some(u), .. } = v.kind
                && !units.iter().any(|k| k.name == u.name)
            {
                units.push(u);
            }
        }
        (self.variables, units)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_hands_out_references_per_type_in_declaration_order() {
        let mut t = Table::new();
        let x = t.add(Variable::output("x", ""));
        let n = t.add(Variable::int_parameter("n", 1, 0, 3, ""));
        let p: [RealRef; 3] =
            t.array(|i| Variable::parameter(format!("p[{i}]"), 0.0, "").unit(units::RAD));
        let b = t.add(Variable::bool_parameter("b", false, ""));
        let d = t.add(Variable::derivative("der(x)", x, "").unit(units::PER_S));
        assert_eq!(
            (x.vr(), n.vr(), p.map(RealRef::vr), b.vr(), d.vr()),
            (0, 0, [1, 2, 3], 0, 4)
        );
        let (vars, used) = t.finish();
        let names: Vec<&str> = vars.iter().map(|v| v.name.as_str()).collect();
        assert_eq!(names, ["x", "n", "p[0]", "p[1]", "p[2]", "b", "der(x)"]);
        assert_eq!(used, [units::RAD, units::PER_S]);
        assert_eq!(
            vars.iter().map(|v| v.vr).collect::<Vec<_>>(),
            [0, 0, 1, 2, 3, 0, 4]
        );
    }

    #[test]
    fn a_variable_of_another_kind_than_its_reference_is_refused_by_name() {
        let mut t = Table::new();
        let mut v = Variable::output("x", "");
        v.kind = VarKind::Integer {
            start: None,
            min: None,
            max: None,
        };
        let _: RealRef = t.add(v);
        let (variables, _) = t.finish();
        let e = crate::variables::tests::info(variables)
            .validate()
            .unwrap_err();
        assert!(
            e.starts_with("x has no value reference: it was declared as a Integer"),
            "{e}"
        );
    }
}
