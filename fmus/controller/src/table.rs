//! What one release of the magnet valve admits into the circuit, from the valve model
//! (`release-table.csv`, made by `python/release_study.py --table` through the valve FMU and
//! built into the binary by `build.rs`): the pressure rise of a 1.5 L circuit at pressure
//! `p`, fed from a supply `lead` above it, for each release length at 1 ms. Between the grid
//! points it interpolates linearly in all three; a circuit of another volume takes the same
//! air, so its rise is scaled by 1.5 L over its volume.

include!(concat!(env!("OUT_DIR"), "/table.rs"));

/// The volume the table was made for.
pub const TABLE_VOLUME: f64 = 1.5e-3;

/// Where `x` falls on a grid `(first, spacing, count)`: the cell and the fraction across it,
/// clamped to the grid.
fn cell((first, spacing, count): (f64, f64, usize), x: f64) -> (usize, f64) {
    let last = count.saturating_sub(2);
    let s = ((x - first) / spacing).max(0.0);
    let i = (s.floor() as usize).min(last);
    (i, (s - i as f64).clamp(0.0, 1.0))
}

/// The table's column of lengths at circuit pressure `p` and supply `supply`: the rise (Pa)
/// of each release length, for a circuit of `volume`. A supply less than the grid's first
/// lead above the circuit admits proportionally less (nothing at no lead).
pub fn column(p: f64, supply: f64, volume: f64) -> [f64; LENGTH_GRID.2] {
    let lead = supply - p;
    let (i, a) = cell(CIRCUIT_GRID, p);
    let (j, b) = cell(LEAD_GRID, lead);
    let below = if lead < LEAD_GRID.0 {
        (lead / LEAD_GRID.0).max(0.0)
    } else {
        1.0
    };
    let scale = below * TABLE_VOLUME / volume;
    let at = |i: usize, j: usize, k: usize| {
        TABLE
            .get(i)
            .and_then(|r| r.get(j))
            .and_then(|r| r.get(k))
            .copied()
            .unwrap_or(0.0)
    };
    std::array::from_fn(|k| {
        let v = (1.0 - a) * (1.0 - b) * at(i, j, k)
            + a * (1.0 - b) * at(i + 1, j, k)
            + (1.0 - a) * b * at(i, j + 1, k)
            + a * b * at(i + 1, j + 1, k);
        v * scale
    })
}

/// The rise a release of `length` (in the model's terms: a valve whose dead time is longer by
/// `d` admits what the model admits for `length - d`) admits by the column.
pub fn admitted(col: &[f64; LENGTH_GRID.2], length: f64) -> f64 {
    let (first, spacing, _) = LENGTH_GRID;
    if length < first {
        return 0.0;
    }
    let (k, f) = cell(LENGTH_GRID, length);
    let a = col.get(k).copied().unwrap_or(0.0);
    let b = col.get(k + 1).copied().unwrap_or(a);
    let beyond = length > first + spacing * (LENGTH_GRID.2 - 1) as f64;
    if beyond {
        b
    } else {
        a + f * (b - a)
    }
}

/// The release length (in the model's terms) at which the column admits `rise`, where it
/// first does; `None` where it never admits as much, or admits it from the grid's start.
pub fn length_for(col: &[f64; LENGTH_GRID.2], rise: f64) -> Option<f64> {
    let (first, spacing, _) = LENGTH_GRID;
    let k = col.iter().position(|&v| v >= rise)?;
    let (lo, hi) = (col.get(k.checked_sub(1)?)?, col.get(k)?);
    let f = if hi > lo {
        (rise - lo) / (hi - lo)
    } else {
        0.0
    };
    Some(first + spacing * ((k - 1) as f64 + f))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_admits_nothing_below_the_dead_time_and_more_the_longer_the_release() {
        let col = column(8.0e5, 11.5e5, TABLE_VOLUME);
        assert!(admitted(&col, 0.030) < 100.0);
        let r40 = admitted(&col, 0.040);
        let r50 = admitted(&col, 0.050);
        assert!(0.12e5 < r40 && r40 < 0.2e5, "{r40}");
        assert!(r50 > r40 && r50 > 1.9e5, "{r50}");
        // the inverse finds the length back
        let l = length_for(&col, r40).unwrap_or(f64::NAN);
        assert!((l - 0.040).abs() < 1e-4, "{l}");
    }

    #[test]
    fn a_larger_circuit_rises_less_and_no_lead_admits_nothing() {
        let small = admitted(&column(8.0e5, 11.5e5, TABLE_VOLUME), 0.05);
        let large = admitted(&column(8.0e5, 11.5e5, 20e-3), 0.05);
        assert!((large - small * 1.5 / 20.0).abs() < 1e-9 * small);
        assert_eq!(admitted(&column(8.0e5, 8.0e5, TABLE_VOLUME), 0.08), 0.0);
    }
}
