//! ONNX Runtime for the services that run models (memory's SigLIP scorer, the perception
//! service's segmenter): the shared library loaded at run time, the one environment a process
//! may have, and the configured execution providers checked before a session is built.
//!
//! Entry points: [`ExecutionProviderKind`] (a config value), [`ModelSettings`] (where a
//! service's model settings are, for error messages) and [`ModelSettings::session`], which
//! loads one `.onnx` file with them.

use std::{
    path::{Path, PathBuf},
    sync::{Mutex, PoisonError},
};

use ort::{environment::Environment, ep::ExecutionProviderDispatch, session::Session};

/// The environment variable naming `libonnxruntime.so` when the config does not.
pub const ORT_DYLIB_ENV: &str = "ORT_DYLIB_PATH";

pub use grapheqa_core::ExecutionProviderKind;

/// Why a model could not be loaded; the message names the setting to change.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct OnnxError(pub String);

/// One service's model settings and where they live in the config file.
#[derive(Debug, Clone, Copy)]
pub struct ModelSettings<'a> {
    /// The config table, as in messages: `memory.siglip`, `perception`.
    pub table: &'a str,
    /// `libonnxruntime.so` as configured; `None` uses [`ORT_DYLIB_ENV`].
    pub ort_dylib_path: Option<&'a Path>,
    /// Execution providers in order of preference; ONNX Runtime runs on the CPU what a GPU
    /// provider does not take.
    pub execution_providers: &'a [ExecutionProviderKind],
    /// Intra-op threads; 0 lets ONNX Runtime choose.
    pub intra_threads: usize,
}

impl ModelSettings<'_> {
    fn install_hint(&self) -> String {
        format!(
            "install it with `scripts/install-onnxruntime.sh` (pip installs the PyPI \
             `onnxruntime` wheel and prints the path of onnxruntime/capi/libonnxruntime.so.*), \
             then set {ORT_DYLIB_ENV} to that path or [onnx] ort_dylib_path ([{}] for this \
             model alone)",
            self.table
        )
    }

    /// The ONNX Runtime library: the configured path, else `ORT_DYLIB_PATH`.
    pub fn ort_dylib_path(&self) -> Result<PathBuf, OnnxError> {
        let path = self
            .ort_dylib_path
            .map(Path::to_path_buf)
            .or_else(|| std::env::var_os(ORT_DYLIB_ENV).map(PathBuf::from))
            .ok_or_else(|| {
                OnnxError(format!(
                    "the ONNX Runtime library is not configured: {}",
                    self.install_hint()
                ))
            })?;
        if !path.is_file() {
            return Err(OnnxError(format!(
                "the ONNX Runtime library {} does not exist: {}",
                path.display(),
                self.install_hint()
            )));
        }
        Ok(path)
    }

    /// ONNX Runtime allows one environment per process: the first model creates it from its
    /// library path, later ones (another service in the same process too) share it.
    fn environment(&self, dylib: &Path) -> Result<Environment, OnnxError> {
        static ENVIRONMENT: Mutex<Option<Environment>> = Mutex::new(None);
        let mut slot = ENVIRONMENT.lock().unwrap_or_else(PoisonError::into_inner);
        if let Some(environment) = slot.as_ref() {
            return Ok(environment.clone());
        }
        let environment = ort::init_from(dylib)
            .map_err(|e| {
                OnnxError(format!(
                    "loading ONNX Runtime from {}: {e}; {}",
                    dylib.display(),
                    self.install_hint()
                ))
            })?
            .with_name("grapheqa")
            .build()
            .map_err(|e| OnnxError(format!("creating the ONNX Runtime environment: {e}")))?;
        *slot = Some(environment.clone());
        Ok(environment)
    }

    /// The configured GPU providers, each checked against the loaded library first: asked for
    /// a provider the library lacks (the CPU-only `onnxruntime` wheel has no CUDA), loading
    /// fails naming the setting instead of ONNX Runtime quietly running on the CPU.
    fn execution_providers(
        &self,
        dylib: &Path,
    ) -> Result<Vec<ExecutionProviderDispatch>, OnnxError> {
        let key = format!("{}.execution_providers", self.table);
        let mut providers = Vec::new();
        for kind in self.execution_providers {
            let (name, provider) = match kind {
                // ONNX Runtime's own fallback: nothing to register.
                ExecutionProviderKind::Cpu => continue,
                ExecutionProviderKind::Cuda => ("cuda", gpu_provider::cuda()),
                ExecutionProviderKind::Tensorrt => ("tensorrt", gpu_provider::tensorrt()),
            };
            let provider = match provider {
                Err(e) => {
                    return Err(OnnxError(format!("listing execution providers: {e}")));
                }
                Ok(None) => {
                    return Err(OnnxError(format!(
                        "{key} asks for \"{name}\", but the ONNX Runtime library {} has no \
                         such provider; point {}.ort_dylib_path at a build that has it (the \
                         onnxruntime-gpu wheel's library, with CUDA installed) or ask for \
                         [\"cpu\"]",
                        dylib.display(),
                        self.table
                    )));
                }
                Ok(Some(provider)) => provider,
            };
            providers.push(provider);
        }
        Ok(providers)
    }

    /// Loads the model at `path` on the configured library, threads and providers.
    pub fn session(&self, path: &Path) -> Result<Session, OnnxError> {
        let dylib = self.ort_dylib_path()?;
        let environment = self.environment(&dylib)?;
        let providers = self.execution_providers(&dylib)?;
        let builder = Session::builder(&environment)
            .map_err(|e| OnnxError(format!("session builder: {e}")))?;
        let builder = if self.intra_threads > 0 {
            builder
                .with_intra_threads(self.intra_threads)
                .map_err(|e| OnnxError(format!("{}.intra_threads: {e}", self.table)))?
        } else {
            builder
        };
        let mut builder = builder
            .with_execution_providers(&providers)
            .map_err(|e| OnnxError(format!("{}.execution_providers: {e}", self.table)))?;
        builder.commit_from_file(path).map_err(|e| {
            OnnxError(format!(
                "{} is not a loadable ONNX model: {e}",
                path.display()
            ))
        })
    }
}

/// A GPU provider, registered only if the loaded library offers it (`Ok(None)` when it does
/// not). ort is loaded at run time, so its provider code links nothing: every build has it, and
/// the CPU and CUDA images differ only in the library they ship.
mod gpu_provider {
    use ort::ep::{CUDA, ExecutionProvider as _, ExecutionProviderDispatch, TensorRT};

    pub(super) fn cuda() -> ort::Result<Option<ExecutionProviderDispatch>> {
        CUDA::is_available().map(|yes| yes.then(|| CUDA::default().build().error_on_failure()))
    }

    pub(super) fn tensorrt() -> ort::Result<Option<ExecutionProviderDispatch>> {
        TensorRT::is_available()
            .map(|yes| yes.then(|| TensorRT::default().build().error_on_failure()))
    }
}
