//! A uniform grid of square cells over the segments' lane-area boxes, for the distance to the
//! nearest lane: each cell lists (ascending) the segments whose box meets it, stored compactly
//! (one offsets array, one id array). A ring search from the point's cell stops as soon as no
//! segment not yet seen can be nearer, so its cost depends on the neighbourhood, not on the
//! size of the network.
use super::segment::LaneSegment;

/// Side of a cell (m), raised so that the grid has at most [`MAX_CELLS`] cells.
const CELL_M: f64 = 8.0;
/// Upper bound on the number of cells (16 MB of offsets).
const MAX_CELLS: usize = 1 << 22;

#[derive(Debug, Clone)]
pub(super) struct Grid {
    /// Lower-left corner of cell (0, 0) (m).
    pub(super) origin: [f64; 2],
    /// Side of a cell (m).
    pub(super) cell_m: f64,
    /// Cells along x.
    pub(super) nx: usize,
    /// Cells along y.
    pub(super) ny: usize,
    /// `start[c]..start[c + 1]` indexes `ids` for cell `c = iy * nx + ix`.
    start: Vec<u32>,
    ids: Vec<u32>,
}

/// Cell coordinate of `v` along one axis, clamped into 0..n.
fn cell_coord(v: f64, lo: f64, cell_m: f64, n: usize) -> usize {
    let f = ((v - lo) / cell_m).floor();
    if f.is_nan() || f < 0.0 {
        0
    } else if f >= (n - 1) as f64 {
        n - 1
    } else {
        f as usize
    }
}

impl Grid {
    /// The grid over `boxes` (xmin, ymin, xmax, ymax per segment, by segment id).
    pub(super) fn new(boxes: &[[f64; 4]]) -> Grid {
        Grid::with_cells(boxes, CELL_M, MAX_CELLS)
    }

    /// The grid over `boxes` (xmin, ymin, xmax, ymax per item, by item id) with cells of
    /// `cell_m`, raised by factors of 1.5 until there are at most `max_cells`.
    pub(super) fn with_cells(boxes: &[[f64; 4]], cell_m: f64, max_cells: usize) -> Grid {
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for b in boxes {
            lo = [lo[0].min(b[0]), lo[1].min(b[1])];
            hi = [hi[0].max(b[2]), hi[1].max(b[3])];
        }
        if boxes.is_empty() {
            (lo, hi) = ([0.0; 2], [0.0; 2]);
        }
        let (wx, wy) = (hi[0] - lo[0], hi[1] - lo[1]);
        let mut cell_m = cell_m;
        while ((wx / cell_m).floor() + 1.0) * ((wy / cell_m).floor() + 1.0) > max_cells as f64 {
            cell_m *= 1.5;
        }
        let nx = (wx / cell_m).floor() as usize + 1;
        let ny = (wy / cell_m).floor() as usize + 1;
        let span = |b: &[f64; 4]| {
            (
                cell_coord(b[0], lo[0], cell_m, nx),
                cell_coord(b[2], lo[0], cell_m, nx),
                cell_coord(b[1], lo[1], cell_m, ny),
                cell_coord(b[3], lo[1], cell_m, ny),
            )
        };
        // Two passes: count, then fill (in id order, so every cell's list is ascending).
        let mut start = vec![0u32; nx * ny + 1];
        for b in boxes {
            let (x0, x1, y0, y1) = span(b);
            for iy in y0..=y1 {
                for ix in x0..=x1 {
                    start[iy * nx + ix + 1] += 1;
                }
            }
        }
        for c in 0..nx * ny {
            start[c + 1] += start[c];
        }
        let mut fill = start.clone();
        let mut ids = vec![0u32; start[nx * ny] as usize];
        for (id, b) in boxes.iter().enumerate() {
            let (x0, x1, y0, y1) = span(b);
            for iy in y0..=y1 {
                for ix in x0..=x1 {
                    let c = iy * nx + ix;
                    ids[fill[c] as usize] = id as u32;
                    fill[c] += 1;
                }
            }
        }
        Grid {
            origin: lo,
            cell_m,
            nx,
            ny,
            start,
            ids,
        }
    }

    fn cell(&self, ix: usize, iy: usize) -> &[u32] {
        self.cell_at(iy * self.nx + ix)
    }

    /// The ids listed in cell `c = iy * nx + ix`, ascending.
    pub(super) fn cell_at(&self, c: usize) -> &[u32] {
        &self.ids[self.start[c] as usize..self.start[c + 1] as usize]
    }

    /// Distance from `p` to the nearest of `segs` ([`LaneSegment::distance_m`]), at most
    /// `max_m`. Scans rings of cells (Chebyshev distance r from the point's cell) and stops
    /// once the nearest found is nearer than the scanned block's boundary: a segment not yet
    /// seen has its box, and so its lane area, outside the block. `p` finite.
    pub(super) fn distance_m(&self, segs: &[LaneSegment], p: [f64; 2], max_m: f64) -> f64 {
        let mut best = max_m;
        if segs.is_empty() {
            return best;
        }
        let fx = ((p[0] - self.origin[0]) / self.cell_m).floor();
        let fy = ((p[1] - self.origin[1]) / self.cell_m).floor();
        // Query cell (may lie outside the grid); far-away points are clamped so that the
        // integers fit.
        let big = 4.0 * (self.nx.max(self.ny) as f64) + 4.0;
        let (qx, qy) = (fx.clamp(-big, big) as i64, fy.clamp(-big, big) as i64);
        let (nx, ny) = (self.nx as i64, self.ny as i64);
        // The first ring that reaches the grid, and the last one that can hold cells.
        let dx_out = (-qx).max(qx - (nx - 1)).max(0);
        let dy_out = (-qy).max(qy - (ny - 1)).max(0);
        let r0 = dx_out.max(dy_out);
        let r_max = (qx.max(nx - 1 - qx)).max(qy.max(ny - 1 - qy)).max(r0);
        let in_cell = fx == qx as f64 && fy == qy as f64;
        let (px, py) = (p[0] - self.origin[0], p[1] - self.origin[1]);
        let c = self.cell_m;
        // Inside a lane area the distance is 0 and nothing is nearer: the scan stops there.
        let scan = |ix: i64, iy: i64, best: &mut f64| {
            for &id in self.cell(ix as usize, iy as usize) {
                *best = best.min(segs[id as usize].distance_m(p));
                if *best == 0.0 {
                    return;
                }
            }
        };
        for r in r0..=r_max {
            if best == 0.0 {
                break;
            }
            if r > 0 {
                // Distance from p to the boundary of the block of rings 0..r-1 (at least
                // (r - 1) cells when p was clamped from far away).
                let k = (r - 1) as f64;
                let lower_m = if in_cell {
                    let left = px - (qx as f64 - k) * c;
                    let right = (qx as f64 + 1.0 + k) * c - px;
                    let down = py - (qy as f64 - k) * c;
                    let up = (qy as f64 + 1.0 + k) * c - py;
                    left.min(right).min(down).min(up)
                } else {
                    k * c
                };
                // The margin covers rounding between the two distances.
                if lower_m - 1e-9 > best {
                    break;
                }
            }
            for iy in (qy - r).max(0)..=(qy + r).min(ny - 1) {
                if iy == qy - r || iy == qy + r {
                    for ix in (qx - r).max(0)..=(qx + r).min(nx - 1) {
                        scan(ix, iy, &mut best);
                    }
                } else {
                    for ix in [qx - r, qx + r] {
                        if (0..nx).contains(&ix) {
                            scan(ix, iy, &mut best);
                        }
                    }
                }
            }
        }
        best
    }
}
