//! The library behind the `rot` command-line converter: the line reader and number tokenizer
//! ([`input`]), the representations ([`repr`]), the two precisions ([`precision`]), the
//! subcommands' work on a row ([`jobs`]) and the streaming loop ([`run`]).
//!
//! The binary (`src/main.rs`) parses the arguments and calls [`run::run`]; the library exists
//! so that the same pipeline can be driven from tests and fuzz targets (`fuzz/`) on in-memory
//! input. It is not a stable API.

pub mod input;
pub mod jobs;
pub mod precision;
pub mod repr;
pub mod run;
