//! Declaring a variable table: the [`Table`] hands out value references as variables
//! are declared, and collects the units they use.

use crate::variables::{Unit, VarKind, Variable};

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
    pub vrs: [u32; N],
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
    /// Declare one variable; its value reference.
    pub fn add(&mut self, mut v: Variable) -> u32 {
        let slot = match v.kind {
            VarKind::Real { .. } => 0,
            VarKind::Integer { .. } => 1,
            VarKind::Boolean { .. } => 2,
        };
        let vr = self.next.get(slot).copied().unwrap_or(UNASSIGNED);
        if let Some(n) = self.next.get_mut(slot) {
            *n += 1;
        }
        v.vr = vr;
        self.variables.push(v);
        vr
    }
    /// Declare `N` variables of one type, `declare(i)` the i-th; their value references.
    pub fn array<const N: usize>(
        &mut self,
        mut declare: impl FnMut(usize) -> Variable,
    ) -> [u32; N] {
        let mut vrs = [UNASSIGNED; N];
        for (i, vr) in vrs.iter_mut().enumerate() {
            *vr = self.add(declare(i));
        }
        vrs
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
    pub fn derivative(&mut self, state: u32) -> u32 {
        let (name, unit) = self.real_mut(state).map_or_else(
            || (format!("state {state}"), None),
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
    pub fn states<const N: usize>(&mut self, states: [u32; N]) -> StateBlock<N> {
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
    pub fn depends_on(&mut self, output: u32, inputs: &[u32]) {
        if let Some(v) = self.real_mut(output) {
            v.depends_on_inputs.extend_from_slice(inputs);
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
        let p: [u32; 3] =
            t.array(|i| Variable::parameter(format!("p[{i}]"), 0.0, "").unit(units::RAD));
        let b = t.add(Variable::bool_parameter("b", false, ""));
        let d = t.add(Variable::derivative("der(x)", x, "").unit(units::PER_S));
        assert_eq!((x, n, p, b, d), (0, 0, [1, 2, 3], 0, 4));
        let (vars, used) = t.finish();
        let names: Vec<&str> = vars.iter().map(|v| v.name.as_str()).collect();
        assert_eq!(names, ["x", "n", "p[0]", "p[1]", "p[2]", "b", "der(x)"]);
        assert_eq!(used, [units::RAD, units::PER_S]);
        assert_eq!(
            vars.iter().map(|v| v.vr).collect::<Vec<_>>(),
            [0, 0, 1, 2, 3, 0, 4]
        );
    }
}
