//! The library behind the `rot` command-line converter: the line reader, number tokenizer and
//! CSV field splitter ([`input`]), column lists and table layouts ([`table`]), the
//! representations ([`repr`]), the two precisions ([`precision`]), the subcommands' work on
//! blocks of rows ([`jobs`]; [`poses`] for rigid transforms), the streaming loop ([`run`]) and
//! the writer ([`output`]). [`motion`] has the jobs that follow a stream through time
//! (`integrate`, `velocity`, `unwrap`), [`stamps`] the exact reading of time columns, and
//! [`estimate`] the jobs that estimate attitudes from measurements (`align`, `ahrs`).
//!
//! The binary (`src/main.rs`) parses the arguments and calls [`run::run`]; the library exists
//! so that the same pipeline can be driven from tests and fuzz targets (`fuzz/`) on in-memory
//! input. It is not a stable API.

pub mod estimate;
pub mod frames;
pub mod input;
pub mod jobs;
pub mod motion;
pub mod output;
pub mod poses;
pub mod precision;
pub mod repr;
pub mod run;
pub mod stamps;
pub mod table;
