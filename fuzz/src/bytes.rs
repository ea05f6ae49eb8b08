//! A total byte decoder: every byte string decodes (missing bytes read as 0),
//! so the fuzzer never wastes inputs on a parse failure.
//!
//! A float is one tag byte and a payload chosen by `tag % 4`:
//! - 0: raw `f64` bits (8 bytes): anything, NaN payloads and subnormals included;
//! - 1: a small value `i16 / 16` (2 bytes): the plausible range of a problem;
//! - 2: a special value, `SPECIALS[tag / 4 % len]` (no payload);
//! - 3: raw `f32` bits (4 bytes), widened.
//!
//! The encoder writes raw `f64` (tag 0) so a scenario round-trips exactly.

#![allow(dead_code)] // also included by the library's tests, which use a part

/// The values that break arithmetic most often.
pub const SPECIALS: [f64; 16] = [
    0.0,
    -0.0,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::MAX,
    f64::MIN,
    f64::MIN_POSITIVE,
    5e-324,
    f64::EPSILON,
    1.0,
    -1.0,
    1e-30,
    1e30,
    core::f64::consts::PI,
    f32::MAX as f64,
];

/// Reads numbers from a byte string; past the end every read gives 0.
pub struct Bytes<'a> {
    data: &'a [u8],
    pos: usize,
}

impl<'a> Bytes<'a> {
    /// A reader at the start of `data`.
    pub fn new(data: &'a [u8]) -> Self {
        Self { data, pos: 0 }
    }

    /// `true` while unread bytes remain.
    pub fn has_more(&self) -> bool {
        self.pos < self.data.len()
    }

    /// One byte (0 past the end).
    pub fn u8(&mut self) -> u8 {
        let b = self.data.get(self.pos).copied().unwrap_or(0);
        self.pos = self.pos.saturating_add(1);
        b
    }

    fn array<const N: usize>(&mut self) -> [u8; N] {
        let mut a = [0u8; N];
        for x in a.iter_mut() {
            *x = self.u8();
        }
        a
    }

    /// A little-endian `u16`.
    pub fn u16(&mut self) -> u16 {
        u16::from_le_bytes(self.array())
    }

    /// A little-endian `u32`.
    pub fn u32(&mut self) -> u32 {
        u32::from_le_bytes(self.array())
    }

    /// A little-endian `u64`.
    pub fn u64(&mut self) -> u64 {
        u64::from_le_bytes(self.array())
    }

    /// A float in the tagged format of the module docs.
    pub fn f64(&mut self) -> f64 {
        let tag = self.u8();
        match tag % 4 {
            0 => f64::from_bits(self.u64()),
            1 => f64::from(i16::from_le_bytes(self.array())) / 16.0,
            2 => SPECIALS[usize::from(tag / 4) % SPECIALS.len()],
            _ => f64::from(f32::from_bits(self.u32())),
        }
    }

    /// `N` floats.
    pub fn floats<const N: usize>(&mut self) -> [f64; N] {
        let mut a = [0.0; N];
        for x in a.iter_mut() {
            *x = self.f64();
        }
        a
    }
}

/// Writes the format [`Bytes`] reads.
#[derive(Default)]
pub struct Writer {
    /// The bytes written so far.
    pub out: Vec<u8>,
}

impl Writer {
    /// One byte.
    pub fn u8(&mut self, x: u8) {
        self.out.push(x);
    }

    /// A little-endian `u64`.
    pub fn u64(&mut self, x: u64) {
        self.out.extend_from_slice(&x.to_le_bytes());
    }

    /// A float, exactly (tag 0, raw bits).
    pub fn f64(&mut self, x: f64) {
        self.u8(0);
        self.u64(x.to_bits());
    }

    /// Several floats.
    pub fn floats(&mut self, xs: &[f64]) {
        for &x in xs {
            self.f64(x);
        }
    }
}
