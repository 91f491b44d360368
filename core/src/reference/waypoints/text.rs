//! A mission's waypoints as text, `"x1, y1; x2, y2; ..."` (m): the syntax
//! of the FMUs' String parameter `waypoints`, parsed into points with the
//! position of the first thing wrong named in the refusal, the survey's
//! text, and (at the path the FMUs use) the numbering of `scenario`.
//! Needs `std` (the text and the points are allocated).

use super::limits::MAX_WAYPOINTS;

/// The numbering of the FMUs' `scenario`, kept at this path for the FMUs;
/// it is defined with the presets it numbers.
pub use crate::reference::presets::SCENARIO_ITEMS;

/// Longest text accepted, bytes (64 points of two 17-digit numbers fit
/// three times over); an FMU's serialized state reserves this much.
pub const MAX_TEXT: usize = 8192;

/// The start value: the survey's waypoints
/// ([`Waypoints::survey`](super::mission::Waypoints::survey), its numbers
/// in full; a test checks that they are the core's).
pub const SURVEY_TEXT: &str = "-34.8, 0; 109.42876039924323, 0; 109.42876039924323, 20; \
    -9.428760399243224, 20; -9.428760399243224, 40; 109.42876039924323, 40; \
    109.42876039924323, 60; -9.428760399243224, 60; -9.428760399243224, 80; \
    109.42876039924323, 80; 109.42876039924323, 100; 0, 100";

/// The points of `text`, at most [`MAX_WAYPOINTS`] (whether there are at
/// least two is the core's check,
/// [`Waypoints::new`](super::mission::Waypoints::new)), or why not:
/// `"waypoints refused at character 9 (point 2): \"x\" is not a number"`
/// (characters counted from 0). Points are separated by `;`, the two
/// coordinates of a point by `,`; spaces around either are allowed, and a
/// `;` after the last point.
pub fn parse(text: &str) -> Result<Vec<[f64; 2]>, String> {
    let refuse = |at: usize, point: usize, why: String| {
        format!("waypoints refused at character {at} (point {point}): {why}")
    };
    if text.len() > MAX_TEXT {
        return Err(format!(
            "waypoints refused: {} bytes, at most {MAX_TEXT}",
            text.len()
        ));
    }
    let mut points = Vec::new();
    let mut start = 0;
    let pieces: Vec<&str> = text.split(';').collect();
    let last = pieces.len() - 1;
    for (i, piece) in pieces.iter().enumerate() {
        let at = char_index(text, start);
        let point = i + 1;
        start += piece.len() + 1;
        if piece.trim().is_empty() {
            if i == last && i > 0 {
                break;
            }
            return Err(refuse(
                at,
                point,
                "an empty point, expected \"x, y\"".into(),
            ));
        }
        // Where the point's text begins, after its spaces.
        let first = at + piece.chars().take_while(|c| c.is_whitespace()).count();
        if points.len() == MAX_WAYPOINTS {
            return Err(refuse(
                first,
                point,
                format!("more than {MAX_WAYPOINTS} waypoints"),
            ));
        }
        let Some((x, y)) = piece.split_once(',') else {
            return Err(refuse(
                first,
                point,
                format!("no comma in {:?}, expected \"x, y\"", piece.trim()),
            ));
        };
        let y_at = char_index(text, byte_of(text, piece) + x.len() + 1);
        let coordinate = |s: &str, at: usize| -> Result<f64, String> {
            let t = s.trim();
            let at = at + s.chars().take_while(|c| c.is_whitespace()).count();
            match t.parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                Ok(_) => Err(refuse(at, point, format!("{t:?} is not a finite number"))),
                Err(_) => Err(refuse(at, point, format!("{t:?} is not a number"))),
            }
        };
        points.push([coordinate(x, at)?, coordinate(y, y_at)?]);
    }
    Ok(points)
}

/// Byte offset of `piece`, a slice of `text`, in `text`.
fn byte_of(text: &str, piece: &str) -> usize {
    piece.as_ptr() as usize - text.as_ptr() as usize
}

/// Character index of byte offset `byte` (a char boundary) of `text`.
fn char_index(text: &str, byte: usize) -> usize {
    text[..byte.min(text.len())].chars().count()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_start_value_is_the_cores_survey() {
        let points = parse(SURVEY_TEXT).unwrap();
        assert_eq!(
            points,
            crate::reference::waypoints::mission::Waypoints::survey().points()
        );
    }

    #[test]
    fn points_with_spaces_and_a_final_semicolon() {
        assert_eq!(
            parse(" 0,0 ;100 , 0; 100,  60 ;").unwrap(),
            [[0.0, 0.0], [100.0, 0.0], [100.0, 60.0]]
        );
        assert_eq!(parse("1e2,-3.5").unwrap(), [[100.0, -3.5]]);
    }

    /// Each kind of malformed text, refused naming where it went wrong.
    #[test]
    fn malformed_text_is_refused_at_its_position() {
        let cases = [
            (
                "0,0; 100 0",
                "at character 5 (point 2): no comma in \"100 0\"",
            ),
            (
                "0,0; 100,abc",
                "at character 9 (point 2): \"abc\" is not a number",
            ),
            (
                "0,0;  NaN,1",
                "at character 6 (point 2): \"NaN\" is not a finite number",
            ),
            (
                "0,0; 1,inf",
                "at character 7 (point 2): \"inf\" is not a finite number",
            ),
            ("0,0;; 1,1", "at character 4 (point 2): an empty point"),
            ("", "at character 0 (point 1): an empty point"),
            // An em space (3 bytes) counts as one character.
            (
                "0,0;\u{2003}1,x",
                "at character 7 (point 2): \"x\" is not a number",
            ),
        ];
        for (text, expected) in cases {
            let e = parse(text).unwrap_err();
            assert!(
                e.starts_with("waypoints refused ") && e.contains(expected),
                "{text:?}: {e}"
            );
        }
        let many: Vec<String> = (0..65).map(|i| format!("{}, 0", 10 * i)).collect();
        let e = parse(&many.join("; ")).unwrap_err();
        assert!(e.contains("(point 65): more than 64 waypoints"), "{e}");
        let at = many[..64].join("; ").chars().count() + 2;
        assert!(e.contains(&format!("at character {at} ")), "{e}");
        let e = parse(&"1".repeat(MAX_TEXT + 1)).unwrap_err();
        assert_eq!(e, "waypoints refused: 8193 bytes, at most 8192");
    }
}
