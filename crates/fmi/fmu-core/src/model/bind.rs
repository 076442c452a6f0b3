//! A model bound to a shell: the type-erased factory behind the C ABI, and the id of the
//! shell's modelDescription.xml kept once per process.

use super::{Check, DynModel, Model, Values};
use crate::table::RealRef;
use crate::variables::ModelInfo;
use std::marker::PhantomData;
use std::sync::OnceLock;

/// A model type, type-erased: what an FMI shell's exported functions are bound to.
pub trait Factory: Sync {
    fn info(&self) -> ModelInfo;
    fn build(&self, v: &Values, warnings: &mut Vec<String>) -> Result<Box<dyn DynModel>, String>;
    fn check_real(&self, vr: u32, value: f64, current: &Values) -> Check;
}

/// What a shell's exported functions are bound to: the model's factory and the id of the
/// shell's modelDescription.xml (see each shell's `bind_model!`).
pub trait Exported: Sync {
    fn factory(&'static self) -> &'static dyn Factory;
    /// The GUID or instantiation token, or why the variable table is invalid.
    fn id(&'static self) -> Result<&'static str, String>;

    /// Instantiation's consistency check between modelDescription.xml and the binary: the
    /// importer's `given` id (named `attribute` in the XML, checked by the standard's
    /// `rule`) against this binary's, or the message of the refusal. The id is the whole
    /// check: tools edit modelDescription.xml (line ends, descriptions, start values) and
    /// the FMU must still load; the resource location is not parsed (importers pass NULL,
    /// "", plain paths or other schemes, and no model of this layer reads resources).
    fn checked_id(
        &'static self,
        given: &str,
        attribute: &str,
        rule: &str,
    ) -> Result<&'static str, String> {
        let own = self
            .id()
            .map_err(|e| format!("the model's variable table is invalid: {e}"))?;
        if given != own {
            return Err(format!(
                "{attribute} {given:?} does not match this binary's {own:?}: modelDescription.xml \
                 and binaries/ come from different builds ({rule})"
            ));
        }
        Ok(own)
    }
}

/// The binding of model type `M` for one shell: the factory and how that shell computes
/// the id of its modelDescription.xml from the table.
pub struct Export<M: Model> {
    bind: Bind<M>,
    make_id: fn(&ModelInfo) -> Result<String, String>,
}

impl<M: Model> Export<M> {
    pub const fn new(make_id: fn(&ModelInfo) -> Result<String, String>) -> Self {
        Export {
            bind: Bind::new(),
            make_id,
        }
    }
}

impl<M: Model> Exported for Export<M> {
    fn factory(&'static self) -> &'static dyn Factory {
        &self.bind
    }
    fn id(&'static self) -> Result<&'static str, String> {
        self.bind.id(self.make_id)
    }
}

/// The [`Factory`] of model type `M`, with the id of the shell's modelDescription.xml.
pub struct Bind<M: Model> {
    model: PhantomData<fn() -> M>,
    /// The model's value references, declared once (plain integers: nothing to free when
    /// the library is unloaded).
    refs: OnceLock<M::Refs>,
    /// The id (GUID, instantiation token: "{8-4-4-4-12}", 38 ASCII bytes, inline: a static
    /// that owns heap memory would leak when an importer unloads the library), or None if
    /// the table is invalid; filled at the first instantiation.
    id: OnceLock<Option<[u8; ID_LEN]>>,
}

/// The length of a [`crate::variables::content_id`].
const ID_LEN: usize = 38;

impl<M: Model> Bind<M> {
    pub const fn new() -> Self {
        Bind {
            model: PhantomData,
            refs: OnceLock::new(),
            id: OnceLock::new(),
        }
    }

    /// The id `make` gives for the model's table (computed once per process and kept), or
    /// why the table is invalid.
    pub fn id(
        &'static self,
        make: fn(&ModelInfo) -> Result<String, String>,
    ) -> Result<&'static str, String> {
        let stored = self
            .id
            .get_or_init(|| make(&described(self)).ok()?.as_bytes().try_into().ok());
        match stored {
            Some(bytes) => core::str::from_utf8(bytes).map_err(|e| e.to_string()),
            // The rare path: say why, computed again rather than stored.
            None => Err(make(&described(self))
                .err()
                .unwrap_or_else(|| format!("the id is not {ID_LEN} characters long"))),
        }
    }
}

impl<M: Model> Default for Bind<M> {
    fn default() -> Self {
        Self::new()
    }
}

impl<M: Model> Factory for Bind<M> {
    fn info(&self) -> ModelInfo {
        M::info()
    }
    fn build(&self, v: &Values, warnings: &mut Vec<String>) -> Result<Box<dyn DynModel>, String> {
        M::build(self.refs.get_or_init(M::refs), v, warnings)
            .map(|m| Box::new(m) as Box<dyn DynModel>)
    }
    #[cfg_attr(target_os = "linux", unsafe(link_section = ".text.hot"))]
    fn check_real(&self, vr: u32, value: f64, current: &Values) -> Check {
        M::check_real(
            self.refs.get_or_init(M::refs),
            RealRef::of(vr),
            value,
            current,
        )
    }
}

/// The description of the model of `factory` as modelDescription.xml states it: the table
/// with the initial unknowns' dependencies probed from the model
/// ([`crate::instance::probe_initial_dependencies`]).
pub fn described(factory: &'static dyn Factory) -> ModelInfo {
    let mut info = factory.info();
    info.initial_knowns = crate::instance::probe_initial_dependencies(factory, &info);
    info
}

/// [`described`] for model type `M`, for the packager and the drift tests (a factory made
/// for the call and kept: a few bytes per call).
pub fn described_model<M: Model>() -> ModelInfo {
    described(Box::leak(Box::new(Bind::<M>::new())))
}
