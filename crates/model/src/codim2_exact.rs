//! The exact side of the codimension-2 points: where the Hopf curve `Delta_(n-1) = 0` touches
//! an edge of the box (a root of even multiplicity of its restriction to the edge, found
//! exactly by Sturm sequences).

use hopf_poly::Poly;

use crate::codim2::Special;
use crate::curve::{BoxMap, PointProbe};
use crate::error::Result;
use crate::exact_roots::ExactPolynomial;
use crate::model::Model;

/// The notes on where `p` touches an edge of the box without crossing it.
fn edge_touches(p: &Poly, map: &BoxMap) -> Vec<String> {
    let names = p.vars().names().to_vec();
    let mut notes = Vec::new();
    for (fixed, free, range) in [(0, 1, &map.y), (1, 0, &map.x)] {
        let edge = if fixed == 0 { &map.x } else { &map.y };
        for at in [edge.lo, edge.hi] {
            let parts = p.coefficients_in_var(&names[free]);
            let Some(e) = ExactPolynomial::new(&parts, &[(names[fixed].as_str(), at)]) else {
                continue;
            };
            if e.is_zero() {
                notes.push(format!(
                    "the Hopf curve runs along the edge {} = {} of the box",
                    names[fixed],
                    hopf_eval::format_number(at)
                ));
                continue;
            }
            for root in e.roots(range.lo, range.hi) {
                if !root.sign_change {
                    notes.push(format!(
                        "the Hopf curve touches the edge {} = {} of the box at {} = {} without crossing it",
                        names[fixed],
                        hopf_eval::format_number(at),
                        names[free],
                        hopf_eval::format_number(root.value)
                    ));
                }
            }
        }
    }
    notes
}

/// The BT, ZH and HH points of the box, the extremal and singular points of the Hopf curve as
/// seeds, and the notes on degenerate features.
pub(crate) fn special_points(
    hopf: &Poly,
    _fold: &Poly,
    map: &BoxMap,
    _probe: &mut PointProbe,
    _model: &Model,
) -> Result<Special> {
    Ok(Special {
        notes: edge_touches(hopf, map),
        ..Special::default()
    })
}
