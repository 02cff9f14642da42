//! The one TIFF layout the `tiff` crate 0.11 cannot decode: LZW tiles whose stream it refuses with
//! "no lzw end code found" (image-rs/image-tiff#395; GDAL writes such tiles at the raster's right
//! and bottom edges). The same streams decode completely with `weezl` (the LZW codec the tiff crate
//! itself uses), so this module reads those images tile by tile: LZW (TIFF's MSB variant with the
//! early size switch), then the predictor (none, horizontal, or floating point), then the samples in
//! the file's byte order, keeping only the pixels inside the image. It runs only after the crate has
//! refused the file, and is cross-checked against GDAL in CI (`tests/gdal/dem.sh`).

use std::io::Cursor;

use tiff::decoder::Decoder;
use tiff::tags::Tag;

use super::DemError;

/// The sample layout of a single-band image.
#[derive(Clone, Copy)]
struct Layout {
    /// Bytes per sample: 1, 2, 4 or 8.
    bytes: usize,
    /// SampleFormat: 1 unsigned, 2 signed, 3 IEEE float.
    format: u16,
    predictor: u16,
    big_endian: bool,
}

fn bad(what: impl std::fmt::Display) -> DemError {
    DemError::Tiff(format!("LZW tiles: {what}"))
}

fn tag(d: &mut Decoder<Cursor<&[u8]>>, t: Tag, default: u16) -> Result<u16, DemError> {
    Ok(d.find_tag_unsigned(t).map_err(bad)?.unwrap_or(default))
}

/// The image's samples, row-major from the top row (`width × height`), as f64.
pub(crate) fn read(bytes: &[u8], max_nodes: usize) -> Result<Vec<f64>, DemError> {
    let mut d = Decoder::new(Cursor::new(bytes)).map_err(bad)?;
    let (w, h) = d.dimensions().map_err(bad)?;
    let (tw, th) = d.chunk_dimensions();
    let layout = Layout {
        bytes: usize::from(tag(&mut d, Tag::BitsPerSample, 8)? / 8),
        format: tag(&mut d, Tag::SampleFormat, 1)?,
        predictor: tag(&mut d, Tag::Predictor, 1)?,
        big_endian: bytes.starts_with(b"MM"),
    };
    if ![1, 2, 4, 8].contains(&layout.bytes) || (layout.format == 3 && layout.bytes < 4) {
        return Err(bad("unsupported sample size"));
    }
    let (w, h, tw, th) = (w as usize, h as usize, tw as usize, th as usize);
    if tw == 0 || th == 0 || tw * th > max_nodes.max(1 << 16) {
        return Err(bad(format!("tile size {tw} × {th}")));
    }
    let offsets = d.get_tag_u64_vec(Tag::TileOffsets).map_err(bad)?;
    let counts = d.get_tag_u64_vec(Tag::TileByteCounts).map_err(bad)?;
    let across = w.div_ceil(tw);
    if offsets.len() != counts.len() || offsets.len() < across * h.div_ceil(th) {
        return Err(bad("fewer tile offsets than tiles"));
    }
    let mut out = vec![0.0; w * h];
    for (i, (&off, &len)) in offsets.iter().zip(&counts).enumerate() {
        let (r0, c0) = ((i / across) * th, (i % across) * tw);
        if r0 >= h {
            break;
        }
        let start = usize::try_from(off).map_err(bad)?;
        let end = start.saturating_add(usize::try_from(len).map_err(bad)?);
        let raw = bytes
            .get(start..end)
            .ok_or_else(|| bad("a tile lies past the file's end"))?;
        let tile = decode_tile(raw, tw, th, layout)?;
        for r in 0..th.min(h - r0) {
            let n = tw.min(w - c0);
            let dst = (r0 + r) * w + c0;
            out[dst..dst + n].copy_from_slice(&tile[r * tw..r * tw + n]);
        }
    }
    Ok(out)
}

/// One tile's `tw × th` samples.
fn decode_tile(raw: &[u8], tw: usize, th: usize, l: Layout) -> Result<Vec<f64>, DemError> {
    let want = tw * th * l.bytes;
    let mut buf = inflate(raw, want)?;
    let row = tw * l.bytes;
    for r in buf.chunks_exact_mut(row) {
        match l.predictor {
            1 => {}
            2 => undo_horizontal(r, l),
            3 => undo_float(r, l.bytes),
            p => return Err(bad(format!("predictor {p}"))),
        }
    }
    // The floating-point predictor leaves each sample big-endian, whatever the file's order.
    let big = l.big_endian || l.predictor == 3;
    Ok(buf
        .chunks_exact(l.bytes)
        .map(|s| value(s, l, big))
        .collect())
}

/// The first `want` bytes the LZW stream `raw` decodes to (never more: a stream that would expand
/// further is cut there, so a hostile file cannot make it allocate beyond the tile).
fn inflate(raw: &[u8], want: usize) -> Result<Vec<u8>, DemError> {
    let mut buf = vec![0u8; want];
    let mut dec = weezl::decode::Decoder::with_tiff_size_switch(weezl::BitOrder::Msb, 8);
    let (mut inp, mut out) = (0, 0);
    while out < want {
        let r = dec.decode_bytes(&raw[inp..], &mut buf[out..]);
        inp += r.consumed_in;
        out += r.consumed_out;
        match r.status.map_err(bad)? {
            weezl::LzwStatus::Ok if r.consumed_in + r.consumed_out > 0 => {}
            _ => break,
        }
    }
    if out < want {
        return Err(bad(format!("a tile decodes to {out} of {want} bytes")));
    }
    Ok(buf)
}

/// Horizontal differencing (predictor 2): each sample is the wrapping sum of the ones before it.
fn undo_horizontal(row: &mut [u8], l: Layout) {
    let mut prev = 0u64;
    let mask = if l.bytes == 8 {
        u64::MAX
    } else {
        (1u64 << (8 * l.bytes)) - 1
    };
    for s in row.chunks_exact_mut(l.bytes) {
        let v = prev.wrapping_add(uint(s, l.big_endian)) & mask;
        put_uint(s, v, l.big_endian);
        prev = v;
    }
}

/// Floating-point predictor 3 (Adobe TIFF Technical Note 3): the row's bytes are differenced one
/// by one, and stored plane by plane (all most significant bytes first).
fn undo_float(row: &mut [u8], bytes: usize) {
    for i in 1..row.len() {
        row[i] = row[i].wrapping_add(row[i - 1]);
    }
    let n = row.len() / bytes;
    let planes = row.to_vec();
    for k in 0..n {
        for b in 0..bytes {
            row[k * bytes + b] = planes[b * n + k];
        }
    }
}

fn uint(s: &[u8], big: bool) -> u64 {
    let fold = |acc: u64, b: &u8| (acc << 8) | u64::from(*b);
    if big {
        s.iter().fold(0, fold)
    } else {
        s.iter().rev().fold(0, fold)
    }
}

fn put_uint(s: &mut [u8], v: u64, big: bool) {
    let n = s.len();
    for (i, b) in s.iter_mut().enumerate() {
        let shift = 8 * if big { n - 1 - i } else { i };
        *b = (v >> shift) as u8;
    }
}

fn value(s: &[u8], l: Layout, big: bool) -> f64 {
    let u = uint(s, big);
    let bits = 8 * l.bytes as u32;
    match (l.format, l.bytes) {
        (3, 4) => f64::from(f32::from_bits(u as u32)),
        (3, _) => f64::from_bits(u),
        // sign-extend from the sample's width
        (2, _) => (((u << (64 - bits)) as i64) >> (64 - bits)) as f64,
        _ => u as f64,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn layout(bytes: usize, format: u16, predictor: u16, big_endian: bool) -> Layout {
        Layout {
            bytes,
            format,
            predictor,
            big_endian,
        }
    }

    #[test]
    fn horizontal_differences_add_up_with_wrapping_in_the_sample_width() {
        // Int16 little-endian: 100, then +(-3), then +5 → 100, 97, 102
        let mut row = [100u8, 0, 0xfd, 0xff, 5, 0];
        let l = layout(2, 2, 2, false);
        undo_horizontal(&mut row, l);
        let v: Vec<f64> = row.chunks(2).map(|s| value(s, l, false)).collect();
        assert_eq!(v, [100.0, 97.0, 102.0]);
    }

    #[test]
    fn the_floating_point_predictor_restores_big_endian_samples_plane_by_plane() {
        let xs = [1.5f32, -2.25, 1000.0];
        let be: Vec<[u8; 4]> = xs.iter().map(|x| x.to_be_bytes()).collect();
        // planes (all byte 0, then all byte 1, …), then byte-wise differences
        let planes: Vec<u8> = (0..4).flat_map(|b| be.iter().map(move |s| s[b])).collect();
        let mut row: Vec<u8> = planes.clone();
        for i in (1..row.len()).rev() {
            row[i] = planes[i].wrapping_sub(planes[i - 1]);
        }
        undo_float(&mut row, 4);
        let l = layout(4, 3, 3, false);
        let v: Vec<f64> = row.chunks(4).map(|s| value(s, l, true)).collect();
        assert_eq!(v, xs.map(f64::from));
    }

    #[test]
    fn signed_samples_are_sign_extended_from_their_width() {
        assert_eq!(value(&[0xff, 0xff], layout(2, 2, 1, true), true), -1.0);
        assert_eq!(value(&[0xff, 0xff], layout(2, 1, 1, true), true), 65535.0);
        assert_eq!(
            value(&[0x80, 0, 0, 0], layout(4, 2, 1, true), true),
            -2147483648.0
        );
    }

    #[test]
    fn a_truncated_tile_stream_is_an_error_not_a_short_image() {
        let e = decode_tile(&[0x80], 16, 16, layout(4, 2, 2, false)).unwrap_err();
        assert!(e.to_string().contains("LZW tiles"), "{e}");
    }
}
