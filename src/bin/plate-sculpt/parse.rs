//! Parsing the command line's number lists.

use glam::DVec3;

/// "x,y,z" with finite numbers.
pub fn vector(text: &str) -> Result<DVec3, String> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    if parts.len() != 3 {
        return Err(format!(
            "\"{text}\" needs three comma-separated numbers x,y,z"
        ));
    }
    let mut v = [0.0; 3];
    for (slot, part) in v.iter_mut().zip(&parts) {
        let value: f64 = part
            .parse()
            .map_err(|_| format!("\"{part}\" is not a number"))?;
        if !value.is_finite() {
            return Err(format!("\"{part}\" is not a finite number"));
        }
        *slot = value;
    }
    Ok(DVec3::from_array(v))
}

/// "x,y,z;x,y,z;..." (a trailing ';' is allowed).
pub fn points(text: &str) -> Result<Vec<DVec3>, String> {
    text.split(';')
        .map(str::trim)
        .filter(|p| !p.is_empty())
        .enumerate()
        .map(|(i, p)| vector(p).map_err(|e| format!("point {}: {e}", i + 1)))
        .collect()
}

/// "WxH" in pixels, each 16 to 8192.
pub fn size(text: &str) -> Result<(u32, u32), String> {
    let (w, h) = text
        .split_once(['x', 'X'])
        .ok_or_else(|| format!("\"{text}\" is not a size like 640x480"))?;
    let parse = |s: &str| {
        s.trim()
            .parse::<u32>()
            .ok()
            .filter(|v| (16..=8192).contains(v))
            .ok_or_else(|| {
                format!("\"{text}\": width and height must be whole numbers from 16 to 8192")
            })
    };
    Ok((parse(w)?, parse(h)?))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_points_and_rejects_junk() {
        assert_eq!(
            points("0,0,0; 1,2,3;").unwrap(),
            vec![DVec3::ZERO, DVec3::new(1.0, 2.0, 3.0)]
        );
        assert!(points("0,0").unwrap_err().contains("three"));
        assert!(points("0,nan,0").unwrap_err().contains("finite"));
        assert!(points("0,x,0").unwrap_err().contains("not a number"));
        assert_eq!(vector("-50,0,0").unwrap(), DVec3::new(-50.0, 0.0, 0.0));
    }

    #[test]
    fn parses_sizes() {
        assert_eq!(size("640x480").unwrap(), (640, 480));
        assert!(size("640").is_err());
        assert!(size("0x480").is_err());
        assert!(size("99999x10").is_err());
    }
}
