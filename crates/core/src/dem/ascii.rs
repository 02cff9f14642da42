//! Esri ASCII grid (`.asc`): a header of `key value` lines (`ncols`, `nrows`, `xllcorner`|`xllcenter`,
//! `yllcorner`|`yllcenter`, `cellsize` or GDAL's `dx` + `dy`, optional `nodata_value`; keys in any case
//! and order), then `nrows × ncols` numbers, the northern row first. `xll/yllcorner` is the outer
//! lower-left corner of the grid; `xll/yllcenter` the centre of the lower-left cell.

use super::{check_nodes, Crs, DemError, Limits, RawDem};

const KEYS: [&str; 10] = [
    "ncols",
    "nrows",
    "xllcorner",
    "yllcorner",
    "xllcenter",
    "yllcenter",
    "cellsize",
    "dx",
    "dy",
    "nodata_value",
];

/// True when the text starts (after white space) with the `ncols` or `nrows` keyword.
pub(crate) fn looks_like_ascii_grid(bytes: &[u8]) -> bool {
    let head: Vec<u8> = bytes
        .iter()
        .skip_while(|b| b.is_ascii_whitespace())
        .take(5)
        .map(|b| b.to_ascii_lowercase())
        .collect();
    head == b"ncols" || head == b"nrows"
}

fn err(s: impl Into<String>) -> DemError {
    DemError::Ascii(s.into())
}

#[derive(Default)]
struct Header {
    values: [Option<f64>; 10],
}

impl Header {
    fn get(&self, k: &str) -> Option<f64> {
        KEYS.iter()
            .position(|x| *x == k)
            .and_then(|i| self.values[i])
    }
    fn need(&self, k: &str) -> Result<f64, DemError> {
        self.get(k).ok_or_else(|| err(format!("header has no {k}")))
    }
    fn count(&self, k: &str) -> Result<usize, DemError> {
        let v = self.need(k)?;
        if !(v >= 1.0 && v.fract() == 0.0 && v < 1e12) {
            return Err(err(format!("{k} = {v} is not a positive whole number")));
        }
        Ok(v as usize)
    }
}

/// Reads the header; returns it with the remaining tokens.
fn header<'a>(
    tokens: &mut std::iter::Peekable<impl Iterator<Item = &'a str>>,
) -> Result<Header, DemError> {
    let mut h = Header::default();
    while let Some(t) = tokens.peek() {
        let k = t.to_ascii_lowercase();
        let Some(i) = KEYS.iter().position(|x| *x == k) else {
            break;
        };
        tokens.next();
        let v = tokens
            .next()
            .ok_or_else(|| err(format!("{k} has no value")))?;
        let v = v
            .parse::<f64>()
            .map_err(|_| err(format!("{k} = {v:?} is not a number")))?;
        if h.values[i].replace(v).is_some() {
            return Err(err(format!("{k} is given twice")));
        }
    }
    Ok(h)
}

/// Reads an Esri ASCII grid whose coordinates are in `crs`.
pub(crate) fn read(bytes: &[u8], limits: &Limits, crs: Crs) -> Result<RawDem, DemError> {
    let text = std::str::from_utf8(bytes).map_err(|e| err(format!("not text: {e}")))?;
    let mut tokens = text.split_ascii_whitespace().peekable();
    let h = header(&mut tokens)?;
    let (cols, rows) = (h.count("ncols")?, h.count("nrows")?);
    check_nodes(rows as u64, cols as u64, limits)?;
    let (dx, dy) = match (h.get("cellsize"), h.get("dx"), h.get("dy")) {
        (Some(c), None, None) => (c, c),
        (None, Some(dx), Some(dy)) => (dx, dy),
        _ => {
            return Err(err(
                "header needs cellsize (or both dx and dy, not both forms)",
            ))
        }
    };
    if !(dx > 0.0 && dy > 0.0 && dx.is_finite() && dy.is_finite()) {
        return Err(err(format!("cell size {dx} × {dy} must be positive")));
    }
    let ll = |corner: &str, center: &str, d: f64| match (h.get(corner), h.get(center)) {
        (Some(v), None) => Ok(v + d / 2.0),
        (None, Some(v)) => Ok(v),
        _ => Err(err(format!(
            "header needs exactly one of {corner}, {center}"
        ))),
    };
    let (x0, y0) = (
        ll("xllcorner", "xllcenter", dx)?,
        ll("yllcorner", "yllcenter", dy)?,
    );
    let n = rows * cols;
    // Every value takes at least two bytes: do not trust the header with the allocation.
    let mut heights = Vec::with_capacity(n.min(bytes.len() / 2 + 1));
    for t in tokens {
        if heights.len() == n {
            return Err(err(format!("more than nrows × ncols = {n} values")));
        }
        let v = t.parse::<f64>().map_err(|_| {
            let k = heights.len();
            err(format!(
                "row {} column {}: {t:?} is not a number",
                k / cols,
                k % cols
            ))
        })?;
        heights.push(v);
    }
    if heights.len() != n {
        return Err(err(format!(
            "{} values, expected nrows × ncols = {n}",
            heights.len()
        )));
    }
    Ok(RawDem {
        crs,
        rows,
        cols,
        // row 0 of the file is the northern row
        first_centre: [x0, y0 + (rows - 1) as f64 * dy],
        step: [dx, -dy],
        heights,
        nodata_value: h.get("nodata_value"),
    })
}
