//! The byte form of FMU state, declared once: every restorable type implements
//! [`Persist`] (write and read in one order), and [`restorable!`] derives `Clone` (reusing
//! allocations), `PartialEq`, `Persist` and the test's per-field perturbation of a struct
//! from its one field list, so that a new field is serialized, restored and compared
//! without a second edit. Sizes are measured by writing into an empty buffer.

use crate::FmuType;
use crate::model::Values;
use crate::state::State;

/// A value of the FMU state's byte form (little-endian).
pub(crate) trait Persist: Sized {
    fn put(&self, w: &mut Writer<'_>);
    fn get(r: &mut Reader<'_>) -> Option<Self>;
    /// Become a copy of `o`, reusing allocations: what a snapshot and a rollback do on the
    /// simulation path (Vec's `clone_from` clears and re-extends, twice the work).
    fn copy_from(&mut self, o: &Self);
    /// A different value of the same shape (tests: every field must be covered).
    #[cfg(test)]
    fn perturb(&mut self);
}

/// Writes into `out`; past its end it only counts, so an empty `out` measures the size.
pub(crate) struct Writer<'a> {
    pub out: &'a mut [u8],
    pub at: usize,
}

impl Writer<'_> {
    pub fn bytes(&mut self, b: &[u8]) {
        let end = self.at + b.len();
        if let Some(dst) = self.out.get_mut(self.at..end) {
            dst.copy_from_slice(b);
        }
        self.at = end;
    }
    pub fn str16(&mut self, s: &str) {
        self.bytes(&(s.len() as u16).to_le_bytes());
        self.bytes(s.as_bytes());
    }
}

/// The number of bytes `v` writes.
pub(crate) fn size_of<T: Persist>(v: &T) -> usize {
    let mut w = Writer {
        out: &mut [],
        at: 0,
    };
    v.put(&mut w);
    w.at
}

pub(crate) struct Reader<'a> {
    pub b: &'a [u8],
    pub at: usize,
}

impl<'a> Reader<'a> {
    pub fn take(&mut self, n: usize) -> Option<&'a [u8]> {
        let s = self.b.get(self.at..self.at.checked_add(n)?)?;
        self.at += n;
        Some(s)
    }
    fn array<const N: usize>(&mut self) -> Option<[u8; N]> {
        self.take(N)?.try_into().ok()
    }
    pub fn str16(&mut self) -> Option<&'a str> {
        let n = u16::from_le_bytes(self.array()?) as usize;
        core::str::from_utf8(self.take(n)?).ok()
    }
    fn remaining(&self) -> usize {
        self.b.len().saturating_sub(self.at)
    }
}

macro_rules! number {
    ($t:ty, $bump:expr) => {
        impl Persist for $t {
            fn put(&self, w: &mut Writer<'_>) {
                w.bytes(&self.to_le_bytes());
            }
            fn get(r: &mut Reader<'_>) -> Option<Self> {
                r.array().map(<$t>::from_le_bytes)
            }
            fn copy_from(&mut self, o: &Self) {
                *self = *o;
            }
            #[cfg(test)]
            fn perturb(&mut self) {
                *self = $bump(*self);
            }
        }
    };
}
number!(u32, |v: u32| v.wrapping_add(1));
number!(u64, |v: u64| v.wrapping_add(1));
number!(i32, |v: i32| v.wrapping_add(1));
number!(f64, |v: f64| v + 1.0);

impl Persist for bool {
    fn put(&self, w: &mut Writer<'_>) {
        w.bytes(&[u8::from(*self)]);
    }
    fn get(r: &mut Reader<'_>) -> Option<Self> {
        match r.take(1)?.first()? {
            0 => Some(false),
            1 => Some(true),
            _ => None,
        }
    }
    fn copy_from(&mut self, o: &Self) {
        *self = *o;
    }
    #[cfg(test)]
    fn perturb(&mut self) {
        *self = !*self;
    }
}

impl Persist for Option<f64> {
    fn put(&self, w: &mut Writer<'_>) {
        self.is_some().put(w);
        self.unwrap_or(0.0).put(w);
    }
    fn get(r: &mut Reader<'_>) -> Option<Self> {
        let some = bool::get(r)?;
        let v = f64::get(r)?;
        Some(some.then_some(v))
    }
    fn copy_from(&mut self, o: &Self) {
        *self = *o;
    }
    #[cfg(test)]
    fn perturb(&mut self) {
        *self = match self {
            Some(_) => None,
            None => Some(1.0),
        };
    }
}

/// A u32 count and the elements.
impl<T: Persist + Default + Copy> Persist for Vec<T> {
    fn put(&self, w: &mut Writer<'_>) {
        (self.len() as u32).put(w);
        self.iter().for_each(|v| v.put(w));
    }
    fn get(r: &mut Reader<'_>) -> Option<Self> {
        let n = u32::get(r)? as usize;
        // Every element takes at least a byte: a corrupt count cannot allocate much.
        if n > r.remaining() {
            return None;
        }
        (0..n).map(|_| T::get(r)).collect()
    }
    fn copy_from(&mut self, o: &Self) {
        // Most of a snapshot's vectors are short or empty (states, inputs, a sampled model's
        // discrete state): those are copied in line, a memcpy call would cost more.
        if self.len() == o.len() {
            if o.len() <= 8 {
                for (d, s) in self.iter_mut().zip(o) {
                    *d = *s;
                }
            } else {
                self.copy_from_slice(o);
            }
        } else {
            self.clear();
            self.extend_from_slice(o);
        }
    }
    #[cfg(test)]
    fn perturb(&mut self) {
        match self.first_mut() {
            Some(v) => v.perturb(),
            None => self.push(T::default()),
        }
    }
}

impl Persist for State {
    fn put(&self, w: &mut Writer<'_>) {
        let code = State::ALL.iter().position(|x| x == self).unwrap_or(0);
        w.bytes(&[code as u8]);
    }
    fn get(r: &mut Reader<'_>) -> Option<Self> {
        State::ALL.get(*r.take(1)?.first()? as usize).copied()
    }
    fn copy_from(&mut self, o: &Self) {
        *self = *o;
    }
    #[cfg(test)]
    fn perturb(&mut self) {
        let at = State::ALL.iter().position(|x| x == self).unwrap_or(0);
        *self = State::ALL[(at + 1) % State::ALL.len()];
    }
}

impl Persist for FmuType {
    fn put(&self, w: &mut Writer<'_>) {
        (*self == FmuType::CoSimulation).put(w);
    }
    fn get(r: &mut Reader<'_>) -> Option<Self> {
        Some(match bool::get(r)? {
            false => FmuType::ModelExchange,
            true => FmuType::CoSimulation,
        })
    }
    fn copy_from(&mut self, o: &Self) {
        *self = *o;
    }
    #[cfg(test)]
    fn perturb(&mut self) {
        *self = match self {
            FmuType::ModelExchange => FmuType::CoSimulation,
            FmuType::CoSimulation => FmuType::ModelExchange,
        };
    }
}

/// Declare a struct of restorable state once: the struct, `Clone` with an allocation-free
/// `clone_from`, `Persist` in field order, and a test-only perturbation of field `i`.
macro_rules! restorable {
    ($(#[$m:meta])* $vis:vis struct $name:ident {
        $($(#[$fm:meta])* $fv:vis $f:ident : $t:ty,)*
    }) => {
        $(#[$m])*
        #[derive(Debug, PartialEq)]
        $vis struct $name { $($(#[$fm])* $fv $f: $t,)* }

        impl Clone for $name {
            fn clone(&self) -> Self {
                $name { $($f: self.$f.clone(),)* }
            }
            fn clone_from(&mut self, o: &Self) {
                $crate::instance::persist::Persist::copy_from(self, o);
            }
        }

        impl $crate::instance::persist::Persist for $name {
            fn put(&self, w: &mut $crate::instance::persist::Writer<'_>) {
                $(self.$f.put(w);)*
            }
            fn get(r: &mut $crate::instance::persist::Reader<'_>) -> Option<Self> {
                Some($name { $($f: $crate::instance::persist::Persist::get(r)?,)* })
            }
            fn copy_from(&mut self, o: &Self) {
                $(self.$f.copy_from(&o.$f);)*
            }
            #[cfg(test)]
            fn perturb(&mut self) {
                $(self.$f.perturb();)*
            }
        }

        #[cfg(test)]
        impl $name {
            /// The names of the fields, in their serialized order.
            #[allow(dead_code)]
            pub const FIELDS: &[&str] = &[$(stringify!($f)),*];
            /// Perturb field `i` only; false past the last field.
            #[allow(dead_code, unused_assignments)]
            pub fn perturb_field(&mut self, i: usize) -> bool {
                use $crate::instance::persist::Persist;
                let mut k = 0;
                $(if k == i { self.$f.perturb(); return true; } k += 1;)*
                false
            }
        }
    };
}
pub(crate) use restorable;

impl Persist for Values {
    fn put(&self, w: &mut Writer<'_>) {
        let Values {
            real,
            integer,
            boolean,
        } = self;
        real.put(w);
        integer.put(w);
        boolean.put(w);
    }
    fn get(r: &mut Reader<'_>) -> Option<Self> {
        Some(Values {
            real: Persist::get(r)?,
            integer: Persist::get(r)?,
            boolean: Persist::get(r)?,
        })
    }
    fn copy_from(&mut self, o: &Self) {
        self.real.copy_from(&o.real);
        self.integer.copy_from(&o.integer);
        self.boolean.copy_from(&o.boolean);
    }
    #[cfg(test)]
    fn perturb(&mut self) {
        let Values {
            real,
            integer,
            boolean,
        } = self;
        real.perturb();
        integer.perturb();
        boolean.perturb();
    }
}

impl Persist for ode::Memory {
    fn put(&self, w: &mut Writer<'_>) {
        let ode::Memory {
            h_next,
            err_old,
            stats:
                ode::Stats {
                    accepted,
                    rejected,
                    rhs_evals,
                },
        } = self;
        for v in [h_next, err_old] {
            v.put(w);
        }
        for v in [accepted, rejected, rhs_evals] {
            v.put(w);
        }
    }
    fn get(r: &mut Reader<'_>) -> Option<Self> {
        Some(ode::Memory {
            h_next: f64::get(r)?,
            err_old: f64::get(r)?,
            stats: ode::Stats {
                accepted: u64::get(r)?,
                rejected: u64::get(r)?,
                rhs_evals: u64::get(r)?,
            },
        })
    }
    fn copy_from(&mut self, o: &Self) {
        *self = *o;
    }
    #[cfg(test)]
    fn perturb(&mut self) {
        self.h_next += 1.0;
        self.err_old += 1.0;
        self.stats.accepted += 1;
        self.stats.rejected += 1;
        self.stats.rhs_evals += 1;
    }
}
