//! A model bound to the FMI 2.0 exports: the core's factory and the GUID of the model's
//! modelDescription.xml, computed once per process.

use fmu_core::{Bind, Factory, Model};
use std::sync::OnceLock;

/// What the exported fmi2* functions are bound to (see [`crate::bind_model!`]).
pub trait Exported: Sync {
    fn factory(&'static self) -> &'static dyn Factory;
    /// The GUID of modelDescription.xml (computed once per process and kept), or why the
    /// variable table is invalid.
    fn guid(&'static self) -> Result<&'static str, String>;
}

/// The binding of model type `M`.
pub struct Export<M: Model> {
    factory: Bind<M>,
    /// The GUID ("{8-4-4-4-12}", 38 ASCII bytes, inline: a static that owns heap memory
    /// would leak when an importer unloads the library), or None if the table is invalid;
    /// filled at the first fmi2Instantiate.
    guid: OnceLock<Option<[u8; GUID_LEN]>>,
}

const GUID_LEN: usize = 38;

impl<M: Model> Export<M> {
    pub const fn new() -> Self {
        Export {
            factory: Bind::new(),
            guid: OnceLock::new(),
        }
    }
}

impl<M: Model> Default for Export<M> {
    fn default() -> Self {
        Self::new()
    }
}

impl<M: Model> Exported for Export<M> {
    fn factory(&'static self) -> &'static dyn Factory {
        &self.factory
    }
    fn guid(&'static self) -> Result<&'static str, String> {
        let stored = self.guid.get_or_init(|| {
            let info = M::info();
            info.validate().ok()?;
            let g = crate::xml::guid(&info).ok()?;
            g.as_bytes().try_into().ok()
        });
        match stored {
            Some(bytes) => core::str::from_utf8(bytes).map_err(|e| e.to_string()),
            // The rare path: say why, computed again rather than stored.
            None => Err(M::info()
                .validate()
                .and_then(|()| crate::xml::guid(&M::info()).map(|_| ()))
                .err()
                .unwrap_or_else(|| "the GUID is not 38 characters long".into())),
        }
    }
}
