//! How wrong an image is against a reference: the error measures of `hypercast bench`.
//!
//! Both images are per-pixel depth (distance along the unit ray; +inf for a miss) and unit normals,
//! row by row. A pixel is misclassified where one image hits and the other misses. Depth and normal
//! errors are taken over the pixels where both hit; with none, they are 0 (nothing to be wrong about),
//! so that every number in a results table is finite.

use glam::DVec3;

/// One image's errors against a reference.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Errors {
    /// Pixels that hit in one image and miss in the other, in % of all pixels.
    pub misclassified_pct: f64,
    /// Depth error over pixels both hit, relative to the box diagonal: RMS, 99th percentile, maximum.
    pub depth_rms: f64,
    pub depth_p99: f64,
    pub depth_max: f64,
    /// Angle between the normals over pixels both hit, in degrees: mean and 99th percentile.
    pub normal_mean_deg: f64,
    pub normal_p99_deg: f64,
    /// Pixels whose depth is NaN, or whose normal at a hit is not a finite nonzero vector.
    pub nan_pixels: usize,
}

/// What one image holds for the comparison.
#[derive(Clone, Copy, Debug)]
pub struct Image<'a> {
    pub depth: &'a [f64],
    pub normals: &'a [DVec3],
}

/// The errors of `image` against `reference` (the same size), with depths relative to `diagonal`.
pub fn compare(reference: Image, image: Image, diagonal: f64) -> Errors {
    let n = reference.depth.len().min(image.depth.len());
    let mut misclassified = 0usize;
    let mut nan_pixels = 0usize;
    let mut depth = Vec::new();
    let mut angles = Vec::new();
    for k in 0..n {
        let (r, d) = (reference.depth[k], image.depth[k]);
        if d.is_nan() {
            nan_pixels += 1;
            continue;
        }
        let (hit_r, hit) = (r.is_finite(), d.is_finite());
        if hit_r != hit {
            misclassified += 1;
            continue;
        }
        if !hit {
            continue;
        }
        depth.push((d - r).abs() / diagonal);
        let m = image.normals.get(k).copied().unwrap_or(DVec3::NAN);
        match angle_deg(reference.normals.get(k).copied().unwrap_or(DVec3::NAN), m) {
            Some(a) => angles.push(a),
            None if !m.is_finite() || m == DVec3::ZERO => nan_pixels += 1,
            // The reference has no direction here (F's gradient vanished): nothing to compare.
            None => {}
        }
    }
    let rms = (depth.iter().map(|e| e * e).sum::<f64>() / depth.len().max(1) as f64).sqrt();
    Errors {
        misclassified_pct: 100.0 * misclassified as f64 / n.max(1) as f64,
        depth_rms: rms,
        depth_p99: percentile(&mut depth, 0.99),
        depth_max: depth.iter().copied().fold(0.0, f64::max),
        normal_mean_deg: angles.iter().sum::<f64>() / angles.len().max(1) as f64,
        normal_p99_deg: percentile(&mut angles, 0.99),
        nan_pixels,
    }
}

/// The angle between two directions in degrees; `None` where either is not a finite nonzero vector.
fn angle_deg(a: DVec3, b: DVec3) -> Option<f64> {
    let (a, b) = (a.try_normalize()?, b.try_normalize()?);
    // atan2 of the cross and dot products stays accurate at small angles, where acos of the dot loses
    // half the digits.
    Some(a.cross(b).length().atan2(a.dot(b)).to_degrees())
}

/// The nearest-rank percentile `q` (0 to 1) of `v`, which it sorts; 0 for an empty `v`.
pub fn percentile(v: &mut [f64], q: f64) -> f64 {
    if v.is_empty() {
        return 0.0;
    }
    v.sort_by(f64::total_cmp);
    let rank = (q * v.len() as f64).ceil() as usize;
    v[rank.clamp(1, v.len()) - 1]
}

/// The nearest-rank percentile of integer counts (evaluations per pixel).
pub fn percentile_u32(v: &[u32], q: f64) -> f64 {
    let mut f: Vec<f64> = v.iter().map(|&e| f64::from(e)).collect();
    percentile(&mut f, q)
}

/// What a stability run concludes about one method on one model, from its errors.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Verdict {
    /// At least [`MISSED_PCT`] of the pixels misclassified.
    MissedGeometry,
    /// The 99th-percentile depth error above [`WRONG_DEPTH`] of the diagonal.
    WrongDepth,
    /// Any NaN pixel.
    NanPixels,
    Fine,
}

pub const MISSED_PCT: f64 = 0.5;
pub const WRONG_DEPTH: f64 = 1e-3;

impl Verdict {
    /// Every verdict that applies, worst first; `[Fine]` when none does.
    pub fn of(e: &Errors) -> Vec<Verdict> {
        let mut v = Vec::new();
        if e.misclassified_pct >= MISSED_PCT {
            v.push(Verdict::MissedGeometry);
        }
        if e.depth_p99 > WRONG_DEPTH {
            v.push(Verdict::WrongDepth);
        }
        if e.nan_pixels > 0 {
            v.push(Verdict::NanPixels);
        }
        if v.is_empty() {
            v.push(Verdict::Fine);
        }
        v
    }

    pub fn text(self) -> &'static str {
        match self {
            Verdict::MissedGeometry => "missed geometry",
            Verdict::WrongDepth => "wrong depth",
            Verdict::NanPixels => "NaN pixels",
            Verdict::Fine => "fine",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const INF: f64 = f64::INFINITY;

    fn errors(r: (&[f64], &[DVec3]), m: (&[f64], &[DVec3]), diagonal: f64) -> Errors {
        compare(
            Image {
                depth: r.0,
                normals: r.1,
            },
            Image {
                depth: m.0,
                normals: m.1,
            },
            diagonal,
        )
    }

    #[test]
    fn an_image_against_itself_has_no_error() {
        let depth = [1.0, INF, 2.5, 3.0];
        let normals = [DVec3::X, DVec3::ZERO, DVec3::Y, DVec3::new(1.0, 1.0, 0.0)];
        let e = errors((&depth, &normals), (&depth, &normals), 2.0);
        assert_eq!(e, Errors::default());
        assert_eq!(Verdict::of(&e), [Verdict::Fine]);
    }

    #[test]
    fn a_known_depth_map_gives_known_errors() {
        // Ten pixels: eight hit in both, one only in the reference, one only in the image.
        let r: Vec<f64> = (0..10)
            .map(|k| {
                if k == 8 {
                    5.0
                } else if k == 9 {
                    INF
                } else {
                    1.0
                }
            })
            .collect();
        let mut m = r.clone();
        m[8] = INF;
        m[9] = 4.0;
        // Of the eight common hits, one is 0.4 off and one 0.2 off, on a diagonal of 2.
        m[0] += 0.4;
        m[1] -= 0.2;
        let n = vec![DVec3::Z; 10];
        let e = errors((&r, &n), (&m, &n), 2.0);
        assert_eq!(e.misclassified_pct, 20.0);
        // Relative errors 0.2, 0.1 and six zeros.
        assert!(
            (e.depth_rms - ((0.04 + 0.01) / 8.0f64).sqrt()).abs() < 1e-12,
            "{e:?}"
        );
        assert!((e.depth_max - 0.2).abs() < 1e-12);
        // The 99th percentile of eight values is the largest.
        assert!((e.depth_p99 - 0.2).abs() < 1e-12);
        assert_eq!(e.normal_mean_deg, 0.0);
        assert_eq!(
            Verdict::of(&e),
            [Verdict::MissedGeometry, Verdict::WrongDepth]
        );
    }

    #[test]
    fn normal_errors_are_angles_in_degrees() {
        let depth = [1.0; 4];
        let r = [DVec3::X; 4];
        // 0°, 90°, 45° and a tiny angle that acos would lose.
        let m = [
            DVec3::X,
            DVec3::Y,
            DVec3::new(1.0, 1.0, 0.0),
            DVec3::new(1.0, 1e-9, 0.0),
        ];
        let e = errors((&depth, &r), (&depth, &m), 1.0);
        assert!((e.normal_mean_deg - (135.0 + 1e-9f64.to_degrees()) / 4.0).abs() < 1e-9);
        assert!((e.normal_p99_deg - 90.0).abs() < 1e-12);
        let small = angle_deg(DVec3::X, m[3]).unwrap();
        assert!((small / 1e-9f64.to_degrees() - 1.0).abs() < 1e-6, "{small}");
    }

    #[test]
    fn nan_depths_and_normals_are_counted_not_compared() {
        let r = [1.0, 1.0, 1.0];
        let n = [DVec3::Z; 3];
        let m = [f64::NAN, 1.0, 1.0];
        let mn = [DVec3::Z, DVec3::NAN, DVec3::Z];
        let e = errors((&r, &n), (&m, &mn), 1.0);
        assert_eq!(e.nan_pixels, 2);
        assert_eq!(e.misclassified_pct, 0.0);
        assert_eq!(Verdict::of(&e), [Verdict::NanPixels]);
    }

    #[test]
    fn percentiles_are_nearest_rank() {
        let mut v: Vec<f64> = (1..=100).rev().map(f64::from).collect();
        assert_eq!(percentile(&mut v, 0.99), 99.0);
        assert_eq!(percentile(&mut v, 0.5), 50.0);
        assert_eq!(percentile(&mut v, 0.0), 1.0);
        assert_eq!(percentile(&mut [], 0.99), 0.0);
        assert_eq!(percentile_u32(&[3, 1, 2], 1.0), 3.0);
    }
}
