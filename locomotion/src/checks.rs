//! Range checks shared by the settings, models and descriptions: each names the first field out
//! of its domain, and its caller turns that into its own typed error.

/// Whether `v` is a finite positive number.
pub(crate) fn is_positive(v: f64) -> bool {
    v.is_finite() && v > 0.0
}

/// Whether `v` is a finite number ≥ 0.
pub(crate) fn is_non_negative(v: f64) -> bool {
    v.is_finite() && v >= 0.0
}

/// The first of `fields` (name, value) that is not a finite positive number.
pub(crate) fn first_not_positive<N: Copy>(fields: &[(N, f64)]) -> Option<(N, f64)> {
    fields.iter().copied().find(|&(_, v)| !is_positive(v))
}

/// The first of `fields` (name, value) that is not a finite number ≥ 0.
pub(crate) fn first_not_non_negative<N: Copy>(fields: &[(N, f64)]) -> Option<(N, f64)> {
    fields.iter().copied().find(|&(_, v)| !is_non_negative(v))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_first_field_out_of_its_domain_is_named() {
        let f = [("a", 1.0), ("b", 0.0), ("c", f64::NAN)];
        assert_eq!(first_not_positive(&f), Some(("b", 0.0)));
        assert_eq!(first_not_non_negative(&f).map(|(n, _)| n), Some("c"));
        assert_eq!(first_not_positive(&[("a", 1.0)]), None);
        assert!(!is_positive(f64::INFINITY) && !is_non_negative(-1e-300));
    }
}
