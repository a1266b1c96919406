//! The serve and model flags shared by every subcommand that simulates.

use std::path::PathBuf;

use clap::Args;

use spinlab::serve_file::toml_lines::{key_of_field, line_of_key};
use spinlab::serve_file::{
    presets, read_layer_and_text, resolve, ModelLayer, NamedServe, Naming, ServeFileError,
    ServeLayer,
};

/// Parses `N` comma-separated numbers ("X,Y,Z"); `form` names them in the error ("X,Y,Z").
pub fn numbers<const N: usize>(text: &str, form: &str) -> Result<[f64; N], String> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    if parts.len() != N {
        return Err(format!(
            "'{text}' is not {N} comma-separated numbers ({form})"
        ));
    }
    let mut out = [0.0; N];
    for (o, p) in out.iter_mut().zip(&parts) {
        *o = p
            .parse::<f64>()
            .map_err(|_| format!("'{p}' is not a number"))?;
    }
    Ok(out)
}

/// Which serve: a preset, a file, or flags (flags override the preset and the file).
#[derive(Args, Debug, Clone, Default)]
pub struct ServeArgs {
    /// A shipped preset (see `spinlab presets`); may repeat where a command draws several.
    #[arg(long, value_name = "NAME")]
    pub preset: Vec<String>,
    /// A serve file (TOML; the README documents its fields).
    #[arg(long, value_name = "FILE.toml")]
    pub serve: Option<PathBuf>,
    /// The serve and model flags: the file's fields, as flags.
    #[command(flatten)]
    pub flags: ServeLayer,
}

impl ServeArgs {
    /// The flags as a serve layer, checked in their units.
    pub fn flag_layer(&self) -> Result<ServeLayer, ServeFileError> {
        let mut layer = self.flags.clone();
        // No model flag given is no model layer (clap may still hand an empty one).
        layer.model = layer.model.filter(|m| *m != ModelLayer::default());
        layer.check(Naming::Flag)?;
        Ok(layer)
    }

    /// Every serve these flags describe: one per `--preset` (or one from the file and flags
    /// alone), each with the file and flags on top.
    pub fn serves(&self) -> Result<Vec<NamedServe>, ServeFileError> {
        let flags = self.flag_layer()?;
        let (file, text) = match self.serve.as_deref().map(read_layer_and_text).transpose()? {
            Some((layer, text)) => (Some(layer), Some(text)),
            None => (None, None),
        };
        let bases: Vec<Option<ServeLayer>> = if self.preset.is_empty() {
            vec![None]
        } else {
            self.preset
                .iter()
                .map(|p| presets::layer(p).map(Some))
                .collect::<Result<_, _>>()?
        };
        bases
            .into_iter()
            .map(|base| {
                let layers: Vec<ServeLayer> = base
                    .into_iter()
                    .chain(file.clone())
                    .chain(Some(flags.clone()))
                    .collect();
                resolve(&layers).map_err(|e| self.located(e, &flags, text.as_deref()))
            })
            .collect()
    }

    /// A value that only the merged serve refuses (the seed model's step, say), named where
    /// it was given: as its flag when a flag set it, else at its line of the `--serve` file.
    fn located(
        &self,
        error: ServeFileError,
        flags: &ServeLayer,
        text: Option<&str>,
    ) -> ServeFileError {
        let ServeFileError::Input(source) = &error else {
            return error;
        };
        let key = key_of_field(&source.field);
        // Whether a flag set the value: then it is not the file's to locate.
        let flagged = toml::Table::try_from(flags).ok().is_some_and(|table| {
            table.contains_key(key)
                || table
                    .get("model")
                    .and_then(|m| m.as_table())
                    .is_some_and(|m| m.contains_key(key))
        });
        if flagged {
            return ServeFileError::Input(Naming::Flag.rename(source.clone()));
        }
        match (&self.serve, text.and_then(|text| line_of_key(text, key))) {
            (Some(path), Some(line)) => ServeFileError::FileValue {
                path: path.display().to_string(),
                line,
                source: source.clone(),
            },
            _ => error,
        }
    }

    /// The layers of the single serve a command takes (preset, file, flags; lowest first),
    /// for a command that varies it further (`spinlab sweep`).
    pub fn single_layers(&self) -> Result<Vec<ServeLayer>, anyhow::Error> {
        if self.preset.len() > 1 {
            return Err(crate::cli::usage(format!(
                "--preset: given {} times; this command takes one serve",
                self.preset.len()
            )));
        }
        // Resolved once, so a bad flag or file is refused as every command refuses it.
        self.single()?;
        let mut layers = Vec::new();
        if let Some(name) = self.preset.first() {
            layers.push(presets::layer(name)?);
        }
        if let Some(path) = &self.serve {
            layers.push(read_layer_and_text(path)?.0);
        }
        layers.push(self.flag_layer()?);
        Ok(layers)
    }

    /// The single serve a command that simulates one serve takes.
    pub fn single(&self) -> Result<NamedServe, anyhow::Error> {
        if self.preset.len() > 1 {
            return Err(crate::cli::usage(format!(
                "--preset: given {} times; this command takes one serve (snapshot draws several)",
                self.preset.len()
            )));
        }
        let mut serves = self.serves()?;
        Ok(serves.remove(0))
    }
}
