//! A model bound to the FMI 3.0 exports: the core's factory and the instantiation token of
//! the model's FMI 3.0 modelDescription.xml, computed once per process.

use fmu_core::{Bind, Factory, Model, ModelInfo};
use std::sync::OnceLock;

/// What the exported fmi3* functions are bound to (see [`crate::bind_model!`]).
pub trait Exported: Sync {
    fn factory(&'static self) -> &'static dyn Factory;
    /// The instantiation token (computed once per process and kept), or why the variable
    /// table is invalid.
    fn token(&'static self) -> Result<&'static str, String>;
}

/// The binding of model type `M`.
pub struct Export<M: Model> {
    factory: Bind<M>,
    /// The token ("{8-4-4-4-12}", 38 ASCII bytes, inline: a static that owns heap memory
    /// would leak when an importer unloads the library), or None if the table is invalid.
    token: OnceLock<Option<[u8; TOKEN_LEN]>>,
}

const TOKEN_LEN: usize = 38;

impl<M: Model> Export<M> {
    pub const fn new() -> Self {
        Export {
            factory: Bind::new(),
            token: OnceLock::new(),
        }
    }
}

impl<M: Model> Default for Export<M> {
    fn default() -> Self {
        Self::new()
    }
}

fn token_of(info: &ModelInfo) -> Result<String, String> {
    info.validate()?;
    crate::xml::token(info)
}

impl<M: Model> Exported for Export<M> {
    fn factory(&'static self) -> &'static dyn Factory {
        &self.factory
    }
    fn token(&'static self) -> Result<&'static str, String> {
        let stored = self
            .token
            .get_or_init(|| token_of(&M::info()).ok()?.as_bytes().try_into().ok());
        match stored {
            Some(bytes) => core::str::from_utf8(bytes).map_err(|e| e.to_string()),
            None => Err(token_of(&M::info())
                .err()
                .unwrap_or_else(|| "the token is not 38 characters long".into())),
        }
    }
}
