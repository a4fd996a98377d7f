//! Messages without allocation: a fixed buffer that `write!` formats into, and the copy of a
//! message into a caller's `char` buffer (NUL-terminated, truncated as `snprintf` does).

use std::fmt::{self, Write};
use std::os::raw::c_char;

/// Capacity of a [`MessageBuffer`] in bytes (longer messages are cut at a character boundary).
pub(crate) const MESSAGE_CAPACITY: usize = 512;

/// A message formatted in place.
pub(crate) struct MessageBuffer {
    bytes: [u8; MESSAGE_CAPACITY],
    len: usize,
}

impl MessageBuffer {
    /// An empty message.
    pub(crate) fn new() -> Self {
        Self {
            bytes: [0; MESSAGE_CAPACITY],
            len: 0,
        }
    }

    /// Replaces the message by `args` (cut to the capacity). Allocation: none.
    pub(crate) fn set(&mut self, args: fmt::Arguments<'_>) {
        self.len = 0;
        // `write_str` below never fails: it cuts instead.
        let _ = self.write_fmt(args);
    }

    /// The message.
    pub(crate) fn as_str(&self) -> &str {
        // Only whole characters are ever stored (see `write_str`).
        std::str::from_utf8(&self.bytes[..self.len]).unwrap_or("")
    }
}

impl Write for MessageBuffer {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        let room = MESSAGE_CAPACITY - self.len;
        let mut take = s.len().min(room);
        while !s.is_char_boundary(take) {
            take -= 1;
        }
        self.bytes[self.len..self.len + take].copy_from_slice(&s.as_bytes()[..take]);
        self.len += take;
        Ok(())
    }
}

/// Copies `message` into `buffer` of `capacity` bytes, NUL-terminated and cut at a character
/// boundary if it does not fit (nothing is written when `buffer` is null or `capacity` is 0).
/// Returns the message's full length in bytes without the NUL, as `snprintf` does, so that a
/// caller can tell it was cut.
///
/// # Safety
/// `buffer`, when not null, must be valid for `capacity` bytes of writes.
pub(crate) unsafe fn copy_message(message: &str, buffer: *mut c_char, capacity: usize) -> usize {
    if !buffer.is_null() && capacity > 0 {
        let mut take = message.len().min(capacity - 1);
        while !message.is_char_boundary(take) {
            take -= 1;
        }
        // SAFETY: the caller guarantees `capacity` writable bytes; take + 1 <= capacity.
        unsafe {
            std::ptr::copy_nonoverlapping(message.as_ptr(), buffer.cast::<u8>(), take);
            *buffer.add(take) = 0;
        }
    }
    message.len()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_long_message_is_cut_at_a_character_boundary() {
        let mut m = MessageBuffer::new();
        let long: String = "é".repeat(MESSAGE_CAPACITY);
        m.set(format_args!("{long}"));
        assert_eq!(m.as_str().len(), MESSAGE_CAPACITY);
        m.set(format_args!("x{long}"));
        assert_eq!(m.as_str().len(), MESSAGE_CAPACITY - 1);
        assert!(m.as_str().starts_with("xé"));
    }

    #[test]
    fn a_copy_is_terminated_and_reports_the_full_length() {
        let mut buf = [0x7f as c_char; 4];
        let n = unsafe { copy_message("héllo", buf.as_mut_ptr(), buf.len()) };
        assert_eq!(n, 6);
        // "hé" is 3 bytes; then the NUL.
        assert_eq!(buf.map(|c| c as u8), [b'h', 0xc3, 0xa9, 0]);
        let mut one = [0x7f as c_char; 1];
        assert_eq!(unsafe { copy_message("abc", one.as_mut_ptr(), 1) }, 3);
        assert_eq!(one[0], 0);
        assert_eq!(unsafe { copy_message("abc", std::ptr::null_mut(), 8) }, 3);
    }
}
