//! Raw device words to protocol values and back, by a mapping [`Point`]: the type, the byte
//! order (`abcd`, `cdab`, `badc`, `dcba`), `value = raw * scale + offset` in the point's unit, then the unit
//! converted to the protocol's (mm -> m, deg -> rad).

use super::mapping::{ByteOrder, Point, ValueType};

/// Why words could not become a value.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ValueError {
    /// Fewer words than the type needs.
    #[error("{got} register(s) for a {needs}-register value")]
    Short {
        /// Words given.
        got: usize,
        /// Words the type takes.
        needs: u16,
    },
    /// A value that does not fit the device type after scaling.
    #[error("{value} does not fit a {ty:?} register value")]
    OutOfRange {
        /// The raw value that was to be written.
        value: String,
        /// The device type.
        ty: ValueType,
    },
}

/// The point's registers in the device's order <-> big-endian words (high word first, high
/// byte first in each): bytes swapped in each register (`badc`, `dcba`), then the words
/// reversed (`cdab`, `dcba`). Its own inverse.
fn reorder(words: &[u16], order: ByteOrder) -> Vec<u16> {
    let mut w: Vec<u16> = if order.swaps_bytes() {
        words.iter().map(|x| x.swap_bytes()).collect()
    } else {
        words.to_vec()
    };
    if order.swaps_words() {
        w.reverse();
    }
    w
}

fn join32(w: &[u16]) -> u32 {
    (u32::from(w[0]) << 16) | u32::from(w[1])
}

fn split32(v: u32) -> [u16; 2] {
    [(v >> 16) as u16, (v & 0xffff) as u16]
}

/// The protocol value of `words` (the point's registers, first one first).
///
/// # Errors
/// Too few words for the type.
pub fn decode<F>(p: &Point<F>, words: &[u16]) -> Result<f64, ValueError> {
    let needs = p.value_type.registers();
    if words.len() < usize::from(needs) {
        return Err(ValueError::Short {
            got: words.len(),
            needs,
        });
    }
    let w = reorder(&words[..usize::from(needs)], p.order);
    let raw = match p.value_type {
        ValueType::U16 => f64::from(w[0]),
        ValueType::I16 => f64::from(w[0] as i16),
        ValueType::Bool => f64::from(u8::from(w[0] != 0)),
        ValueType::U32 => f64::from(join32(&w)),
        ValueType::I32 => f64::from(join32(&w) as i32),
        ValueType::F32 => f64::from(f32::from_bits(join32(&w))),
        ValueType::F64 => {
            f64::from_bits((u64::from(join32(&w[0..2])) << 32) | u64::from(join32(&w[2..4])))
        }
    };
    Ok(p.to_protocol(raw))
}

/// The words that hold the protocol value `value` at the point (the inverse of [`decode`],
/// rounded to the type).
///
/// # Errors
/// The scaled value does not fit the type.
pub fn encode<F>(p: &Point<F>, value: f64) -> Result<Vec<u16>, ValueError> {
    let raw = p.to_raw(value);
    let out_of_range = || ValueError::OutOfRange {
        value: format!("{raw}"),
        ty: p.value_type,
    };
    let int = |lo: f64, hi: f64| {
        let r = raw.round();
        if r.is_finite() && (lo..=hi).contains(&r) {
            Ok(r)
        } else {
            Err(out_of_range())
        }
    };
    let big: Vec<u16> = match p.value_type {
        ValueType::Bool => return Ok(vec![u16::from(raw != 0.0)]),
        ValueType::U16 => vec![int(0.0, f64::from(u16::MAX))? as u16],
        ValueType::I16 => vec![int(f64::from(i16::MIN), f64::from(i16::MAX))? as i16 as u16],
        ValueType::U32 => split32(int(0.0, f64::from(u32::MAX))? as u32).to_vec(),
        ValueType::I32 => {
            split32(int(f64::from(i32::MIN), f64::from(i32::MAX))? as i32 as u32).to_vec()
        }
        ValueType::F32 => {
            let f = raw as f32;
            if !f.is_finite() {
                return Err(out_of_range());
            }
            split32(f.to_bits()).to_vec()
        }
        ValueType::F64 => {
            if !raw.is_finite() {
                return Err(out_of_range());
            }
            let bits = raw.to_bits();
            [
                split32((bits >> 32) as u32),
                split32((bits & 0xffff_ffff) as u32),
            ]
            .concat()
        }
    };
    Ok(reorder(&big, p.order))
}

#[cfg(test)]
mod tests {
    use super::super::mapping::{Location, Unit};
    use super::*;

    fn point(
        value_type: ValueType,
        order: ByteOrder,
        scale: f64,
        offset: f64,
        unit: Unit,
    ) -> Point<()> {
        Point {
            field: (),
            location: Location::Register(super::super::mapping::Table::Holding, 0),
            value_type,
            order,
            scale,
            offset,
            unit,
        }
    }

    #[test]
    fn known_words_decode_to_si() {
        // 1234.5 mm as a big-endian f32: 0x449A 0x5000.
        let p = point(ValueType::F32, ByteOrder::Abcd, 1.0, 0.0, Unit::Mm);
        assert!((decode(&p, &[0x449a, 0x5000]).unwrap() - 1.2345).abs() < 1e-9);
        let p = point(ValueType::F32, ByteOrder::Cdab, 1.0, 0.0, Unit::Mm);
        assert!((decode(&p, &[0x5000, 0x449a]).unwrap() - 1.2345).abs() < 1e-9);
        // -90.0 degrees as i16 tenths.
        let p = point(ValueType::I16, ByteOrder::Abcd, 0.1, 0.0, Unit::Deg);
        let v = decode(&p, &[(-900i16) as u16]).unwrap();
        assert!((v + std::f64::consts::FRAC_PI_2).abs() < 1e-12, "{v}");
        // A current in tenths of mA with an offset.
        let p = point(ValueType::U16, ByteOrder::Abcd, 0.1, -5.0, Unit::Ma);
        assert!((decode(&p, &[455]).unwrap() - 40.5).abs() < 1e-12);
        let p = point(ValueType::Bool, ByteOrder::Abcd, 1.0, 0.0, Unit::None);
        assert!((decode(&p, &[7]).unwrap() - 1.0).abs() < f64::EPSILON);
        assert_eq!(
            decode(
                &point(ValueType::U32, ByteOrder::Abcd, 1.0, 0.0, Unit::None),
                &[1]
            ),
            Err(ValueError::Short { got: 1, needs: 2 })
        );
    }

    #[test]
    fn the_four_byte_orders_read_the_same_value() {
        // 1234.5 as an f32 is the bytes A B C D = 44 9A 50 00.
        for (order, words) in [
            (ByteOrder::Abcd, [0x449a, 0x5000]),
            (ByteOrder::Cdab, [0x5000, 0x449a]),
            (ByteOrder::Badc, [0x9a44, 0x0050]),
            (ByteOrder::Dcba, [0x0050, 0x9a44]),
        ] {
            let p = point(ValueType::F32, order, 1.0, 0.0, Unit::None);
            assert!(
                (decode(&p, &words).unwrap() - 1234.5).abs() < 1e-9,
                "{order:?}"
            );
            assert_eq!(encode(&p, 1234.5).unwrap(), words, "{order:?}");
        }
        // A 16-bit value: only the bytes of its register swap (-900 = 0xFC7C).
        let p = point(ValueType::I16, ByteOrder::Badc, 1.0, 0.0, Unit::None);
        assert!((decode(&p, &[0x7cfc]).unwrap() + 900.0).abs() < 1e-12);
        let p = point(ValueType::I16, ByteOrder::Cdab, 1.0, 0.0, Unit::None);
        assert!((decode(&p, &[0xfc7c]).unwrap() + 900.0).abs() < 1e-12);
    }

    #[test]
    fn encode_inverts_decode_and_refuses_what_does_not_fit() {
        for (t, v) in [
            (ValueType::F32, 0.731),
            (ValueType::F64, -12.345_678_9),
            (ValueType::I32, -1.25),
            (ValueType::U32, 3.5),
            (ValueType::I16, -0.5),
            (ValueType::U16, 0.2),
        ] {
            for order in [
                ByteOrder::Abcd,
                ByteOrder::Cdab,
                ByteOrder::Badc,
                ByteOrder::Dcba,
            ] {
                let p = point(t, order, 0.001, 0.0, Unit::M);
                let words = encode(&p, v).unwrap();
                let back = decode(&p, &words).unwrap();
                assert!(
                    (back - v).abs() < 1e-3,
                    "{t:?} {order:?}: {v} -> {words:?} -> {back}"
                );
            }
        }
        let p = point(ValueType::U16, ByteOrder::Abcd, 1.0, 0.0, Unit::None);
        assert!(matches!(
            encode(&p, -1.0),
            Err(ValueError::OutOfRange { .. })
        ));
        assert!(matches!(
            encode(&p, 70_000.0),
            Err(ValueError::OutOfRange { .. })
        ));
        assert_eq!(
            encode(
                &point(ValueType::Bool, ByteOrder::Abcd, 1.0, 0.0, Unit::None),
                1.0
            )
            .unwrap(),
            vec![1]
        );
    }
}
