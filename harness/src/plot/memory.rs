//! Figures rendered in memory: a plotters bitmap drawn into a buffer and encoded as PNG bytes (the mission
//! report embeds them), and the decimation that keeps a long trace cheap to draw.

use plotters::coord::Shift;
use plotters::prelude::*;

/// The drawing area a [`png`] closure draws on.
pub type Area<'a> = DrawingArea<BitMapBackend<'a>, Shift>;

/// Draws with `draw` on a white `w` × `h` px bitmap and returns the PNG bytes and what `draw` returned.
pub fn png<T>((w, h): (u32, u32), draw: impl FnOnce(&Area) -> Result<T, String>) -> Result<(Vec<u8>, T), String> {
    let mut rgb = vec![0u8; w as usize * h as usize * 3];
    let out = {
        let root = BitMapBackend::with_buffer(&mut rgb, (w, h)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let out = draw(&root)?;
        root.present().map_err(|e| e.to_string())?;
        out
    };
    let mut bytes = Vec::new();
    let mut enc = ::png::Encoder::new(&mut bytes, w, h);
    enc.set_color(::png::ColorType::Rgb);
    enc.set_depth(::png::BitDepth::Eight);
    enc.set_compression(::png::Compression::Fast);
    let mut writer = enc.write_header().map_err(|e| e.to_string())?;
    writer.write_image_data(&rgb).map_err(|e| e.to_string())?;
    writer.finish().map_err(|e| e.to_string())?;
    Ok((bytes, out))
}

/// At most about `max` of `points` for a time series: the points are cut into `max / 2` consecutive buckets and
/// each bucket keeps its lowest and highest y, in their original order, so spikes and minima survive.
pub fn decimate_minmax(points: &[(f64, f64)], max: usize) -> Vec<(f64, f64)> {
    let buckets = (max / 2).max(1);
    if points.len() <= max {
        return points.to_vec();
    }
    let size = points.len().div_ceil(buckets);
    let mut out = Vec::with_capacity(2 * buckets + 1);
    for chunk in points.chunks(size) {
        let lo = chunk.iter().enumerate().min_by(|a, b| a.1 .1.total_cmp(&b.1 .1)).map(|(i, _)| i);
        let hi = chunk.iter().enumerate().max_by(|a, b| a.1 .1.total_cmp(&b.1 .1)).map(|(i, _)| i);
        if let (Some(lo), Some(hi)) = (lo, hi) {
            let (a, b) = (lo.min(hi), lo.max(hi));
            out.push(chunk[a]);
            if b != a {
                out.push(chunk[b]);
            }
        }
    }
    if let (Some(last), Some(end)) = (points.last(), out.last()) {
        if last != end {
            out.push(*last);
        }
    }
    out
}

/// At most `max` + 1 of `points` for a path: every k-th point and the last one.
pub fn decimate_stride<T: Copy>(points: &[T], max: usize) -> Vec<T> {
    if points.is_empty() {
        return Vec::new();
    }
    let k = points.len().div_ceil(max.max(1)).max(1);
    let mut out: Vec<T> = points.iter().step_by(k).copied().collect();
    if !(points.len() - 1).is_multiple_of(k) {
        out.extend(points.last().copied());
    }
    out
}

/// `n` + 1 points of a circle of radius `r` about the origin.
pub fn circle(r: f64, n: usize) -> Vec<(f64, f64)> {
    (0..=n).map(|k| (k as f64 * std::f64::consts::TAU / n as f64).sin_cos()).map(|(s, c)| (r * c, r * s)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn minmax_decimation_keeps_every_bucket_extreme_and_the_ends() {
        // A slow sine with one spike up and one down: both must survive a 100× cut.
        let mut pts: Vec<(f64, f64)> = (0..20_000).map(|i| (i as f64, (i as f64 / 3000.0).sin())).collect();
        pts[7_777].1 = 50.0;
        pts[12_345].1 = -50.0;
        let d = decimate_minmax(&pts, 200);
        assert!(d.len() <= 201, "{} points", d.len());
        assert!(d.contains(&pts[7_777]) && d.contains(&pts[12_345]), "spikes kept");
        assert_eq!((d[0], *d.last().unwrap()), (pts[0], pts[19_999]));
        assert!(d.windows(2).all(|w| w[1].0 > w[0].0), "original order");
        assert_eq!(decimate_minmax(&pts[..150], 200), pts[..150].to_vec(), "short series untouched");
    }

    #[test]
    fn stride_decimation_keeps_first_and_last() {
        let pts: Vec<usize> = (0..1001).collect();
        let d = decimate_stride(&pts, 100);
        assert!(d.len() <= 101 && d[0] == 0 && *d.last().unwrap() == 1000, "{d:?}");
        assert!(decimate_stride::<usize>(&[], 10).is_empty());
        assert_eq!(decimate_stride(&[1, 2, 3], 10), vec![1, 2, 3]);
    }
}
