//! A DH table's named frames (`frames:`), each rigidly attached to a link frame, and its
//! links' masses (`masses:`): what the tree methods (`frame_poses`, `frame_jacobians`, the
//! mass properties) need of a table.

use super::*;

/// Rules: a frame's name is its own, and gives no method the chain already has
/// (`jacobian_tool`); its link is one of the table's frames {0}..{N}; its origin is
/// `xyz(..) rpy(..)`, constants or parameters.
pub(super) fn check_frames(frames: &[crate::parse::ast::FrameInput], links: usize, b: &mut Builder, cx: &mut Ctxt) -> Vec<(Ident, usize, FrameCells)> {
    let mut out = Vec::new();
    let owners = BTreeMap::new();
    for (k, f) in frames.iter().enumerate() {
        if frames[..k].iter().any(|g| g.name == f.name) {
            cx.error(f.name.span(), format!("two frames named `{}`: give each a name of its own", f.name));
            continue;
        }
        if symbol::RESERVED_FRAME_NAMES.contains(&f.name.to_string().as_str()) {
            cx.error(f.name.span(), format!("a frame named `{0}` would give the methods `forward_{0}` and `jacobian_{0}`, and a robot already has a method of one of those names: rename it", f.name));
            continue;
        }
        let link = match f.link.base10_parse::<usize>() {
            Ok(i) if i <= links => i,
            _ => {
                cx.error(f.link.span(), format!("no link frame {{{}}}: the table's frames are {{0}} (its base) to {{{links}}}", f.link));
                continue;
            }
        };
        let what = format!("frame `{}`", f.name);
        match &f.fixed.form {
            FixedForm::Origin { xyz, rpy } => {
                if let Some(cells) = check_origin(&what, xyz.as_ref(), rpy.as_ref(), &owners, b, cx) {
                    out.push((f.name.clone(), link, cells));
                }
            }
            FixedForm::Rows(_) => cx.error(f.fixed.span, format!("write the {what}'s place in its link's frame as an origin, `xyz(x, y, z) rpy(roll, pitch, yaw)`")),
        }
    }
    out
}

/// Rules: one `(mass, cx, cy, cz)` row per link, numbers only (the mass in kg, not
/// negative; the centre in the link's frame, in the table's length unit).
pub(super) fn check_masses(rows: &[Row], span: Span, links: usize, cx: &mut Ctxt) -> Option<Vec<(f64, [Number; 3])>> {
    if rows.len() != links {
        cx.error(span, format!("{} rows in `masses` for {links} links: write one (mass, cx, cy, cz) per link, its centre in the link's frame", rows.len()));
        return None;
    }
    let mut out = Vec::new();
    let before = cx.count();
    for (i, row) in rows.iter().enumerate() {
        if row.cells.len() != 4 {
            cx.error(row.span, format!("link {}'s mass row has {} cells: write (mass, cx, cy, cz)", i + 1, row.cells.len()));
            continue;
        }
        let mut values = [Number::ZERO; 4];
        for (slot, cell) in values.iter_mut().zip(&row.cells) {
            match cell::evaluate_cell(cell) {
                Ok(lin) if lin.symbols.is_empty() && lin.pi.is_zero() && lin.constant.to_f64().is_finite() => *slot = lin.constant,
                Ok(_) => cx.push(cell.error("a mass or a centre is a number (kg, or the table's length unit): parameters and angles do not go here")),
                Err(e) => cx.push(e),
            }
        }
        let mass = values[0].to_f64();
        if mass < 0.0 {
            cx.push(row.cells[0].error(format!("link {}'s mass is negative: a link's mass is zero or more", i + 1)));
        }
        out.push((mass, [values[1], values[2], values[3]]));
    }
    (cx.count() == before).then_some(out)
}
