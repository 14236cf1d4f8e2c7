//! `WasmArray`'s numbers: a `Vec` in wasm memory that the batch functions read and write in
//! place, by swapping it into a batch slot for the call (no copy).

use wasm_bindgen::prelude::*;

use crate::buffers::{grow, BUF32, BUF64};
use crate::error::refuse;

macro_rules! wasm_array {
    ($name:ident, $buf:ident, $R:ty) => {
        /// Numbers that live in wasm memory (the JS `WasmArray`), which the batch functions
        /// read and write in place: before a kernel call its `Vec` is swapped into a batch
        /// slot (no copy), and swapped back after it.
        #[wasm_bindgen]
        pub struct $name {
            data: Vec<$R>,
        }

        #[wasm_bindgen]
        impl $name {
            /// `len` zeros, or `None` if they cannot be allocated
            /// ([`error_kind`](crate::error_kind) says so).
            #[must_use]
            pub fn create(len: usize) -> Option<$name> {
                let mut data = Vec::new();
                match grow(&mut data, len) {
                    Ok(()) => Some($name { data }),
                    Err(f) => {
                        refuse(f);
                        None
                    }
                }
            }

            /// Byte address of the numbers (stable while they are not lent).
            #[must_use]
            pub fn ptr(&self) -> usize {
                self.data.as_ptr() as usize
            }

            /// How many numbers.
            #[must_use]
            pub fn len(&self) -> usize {
                self.data.len()
            }

            /// True if there are none.
            #[must_use]
            pub fn is_empty(&self) -> bool {
                self.data.is_empty()
            }

            /// Swaps the numbers with batch slot `slot` (0–3): once to lend them to a kernel
            /// call, once more to take them back. False if refused.
            pub fn swap(&mut self, slot: u32) -> bool {
                $buf.with(|b| match b.try_borrow_mut() {
                    Ok(mut b) => match b.get_mut(slot as usize).filter(|_| slot <= 3) {
                        Some(v) => {
                            core::mem::swap(v, &mut self.data);
                            true
                        }
                        None => false,
                    },
                    Err(_) => false,
                })
            }
        }
    };
}
wasm_array!(RawF32, BUF32, f32);
wasm_array!(RawF64, BUF64, f64);
