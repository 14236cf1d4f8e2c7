//! The words of the estimation layer that carry no numbers, shared by both precisions.
