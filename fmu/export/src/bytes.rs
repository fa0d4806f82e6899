//! A little-endian byte reader for models' `deserialize`: every read is bounds-checked
//! and fails with "<what>: truncated" instead of panicking, so malformed FMU state
//! bytes become an Error status.

/// Reads little-endian values from a byte slice.
#[derive(Debug)]
pub struct ByteReader<'a> {
    bytes: &'a [u8],
    at: usize,
    what: &'static str,
}

impl<'a> ByteReader<'a> {
    /// A reader over `bytes`; `what` names the data in error messages ("tracker state").
    #[must_use]
    pub fn new(bytes: &'a [u8], what: &'static str) -> Self {
        Self { bytes, at: 0, what }
    }

    /// The next `n` bytes.
    ///
    /// # Errors
    /// "<what>: truncated" when fewer than `n` bytes are left.
    pub fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self
            .at
            .checked_add(n)
            .filter(|&e| e <= self.bytes.len())
            .ok_or_else(|| format!("{}: truncated", self.what))?;
        let s = &self.bytes[self.at..end];
        self.at = end;
        Ok(s)
    }

    fn array<const N: usize>(&mut self) -> Result<[u8; N], String> {
        Ok(self.take(N)?.try_into().expect("take returned N bytes"))
    }

    /// One byte.
    ///
    /// # Errors
    /// When truncated.
    pub fn u8(&mut self) -> Result<u8, String> {
        Ok(self.take(1)?[0])
    }

    /// A `u32`.
    ///
    /// # Errors
    /// When truncated.
    pub fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.array()?))
    }

    /// An `i32`.
    ///
    /// # Errors
    /// When truncated.
    pub fn i32(&mut self) -> Result<i32, String> {
        Ok(i32::from_le_bytes(self.array()?))
    }

    /// A `u64`.
    ///
    /// # Errors
    /// When truncated.
    pub fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.array()?))
    }

    /// A `u128`.
    ///
    /// # Errors
    /// When truncated.
    pub fn u128(&mut self) -> Result<u128, String> {
        Ok(u128::from_le_bytes(self.array()?))
    }

    /// An `f64`.
    ///
    /// # Errors
    /// When truncated.
    pub fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_le_bytes(self.array()?))
    }

    /// Succeeds when every byte was read.
    ///
    /// # Errors
    /// "<what>: trailing bytes" otherwise.
    pub fn finish(&self) -> Result<(), String> {
        if self.at == self.bytes.len() {
            Ok(())
        } else {
            Err(format!("{}: trailing bytes", self.what))
        }
    }

    /// Bytes read so far.
    #[must_use]
    pub fn position(&self) -> usize {
        self.at
    }
}

#[cfg(test)]
mod tests {
    use super::ByteReader;

    #[test]
    fn reads_and_refuses_truncation() {
        let mut b = Vec::new();
        b.extend(7u32.to_le_bytes());
        b.extend((-3i32).to_le_bytes());
        b.extend(1.5f64.to_le_bytes());
        b.push(9);
        let mut r = ByteReader::new(&b, "demo state");
        assert_eq!((r.u32(), r.i32(), r.f64(), r.u8()), (Ok(7), Ok(-3), Ok(1.5), Ok(9)));
        assert!(r.finish().is_ok());
        assert_eq!(r.u64(), Err("demo state: truncated".to_string()));
        let r = ByteReader::new(&b, "demo state");
        assert_eq!(r.finish(), Err("demo state: trailing bytes".to_string()));
    }
}
