//! The far nodes of a [`super::DistanceGrid`]: their distance to the band and their side.

use super::build::Lattice;

/// The squared Euclidean distance (in units of the spacing) from every node to the nearest
/// `seed` node, exact: the lower envelope of parabolas along x, then y, then z (Felzenszwalb &
/// Huttenlocher, *Distance Transforms of Sampled Functions*, 2012).
pub(super) fn distance_transform(lattice: &Lattice, seed: &[bool]) -> Vec<f32> {
    let mut d: Vec<f32> = seed
        .iter()
        .map(|&s| if s { 0.0 } else { f32::INFINITY })
        .collect();
    let [nx, ny, nz] = lattice.dims;
    let longest = nx.max(ny).max(nz);
    let mut line = vec![0f32; longest];
    let mut out = vec![0f32; longest];
    let mut sites = vec![0usize; longest];
    let mut bounds = vec![0f64; longest + 1];
    let strides = [1, nx, nx * ny];
    for axis in 0..3 {
        let n = lattice.dims[axis];
        let stride = strides[axis];
        let (a, b) = match axis {
            0 => (1, 2),
            1 => (0, 2),
            _ => (0, 1),
        };
        for u in 0..lattice.dims[a] {
            for w in 0..lattice.dims[b] {
                let start = u * strides[a] + w * strides[b];
                for q in 0..n {
                    line[q] = d[start + q * stride];
                }
                envelope(&line[..n], &mut out[..n], &mut sites, &mut bounds);
                for q in 0..n {
                    d[start + q * stride] = out[q];
                }
            }
        }
    }
    d
}

/// `out[q] = min_p ((q − p)² + f[p])` over the finite `f[p]` (∞ when none is).
fn envelope(f: &[f32], out: &mut [f32], sites: &mut [usize], bounds: &mut [f64]) {
    let Some(first) = f.iter().position(|v| v.is_finite()) else {
        out.fill(f32::INFINITY);
        return;
    };
    let height = |p: usize| f[p] as f64 + (p * p) as f64;
    let mut k = 0;
    sites[0] = first;
    bounds[0] = f64::NEG_INFINITY;
    bounds[1] = f64::INFINITY;
    for (q, value) in f.iter().enumerate().skip(first + 1) {
        if !value.is_finite() {
            continue;
        }
        loop {
            let p = sites[k];
            let s = (height(q) - height(p)) / (2.0 * (q - p) as f64);
            if s <= bounds[k] {
                k -= 1;
            } else {
                k += 1;
                sites[k] = q;
                bounds[k] = s;
                bounds[k + 1] = f64::INFINITY;
                break;
            }
        }
    }
    k = 0;
    for (q, o) in out.iter_mut().enumerate() {
        while bounds[k + 1] < q as f64 {
            k += 1;
        }
        let p = sites[k];
        let gap = q.abs_diff(p) as f64;
        *o = (gap * gap + f[p] as f64) as f32;
    }
}

/// Which nodes are outside: those joined to the lattice's boundary by a path of neighbouring
/// (6-connected) nodes none of which is in the `band`.
pub(super) fn flood_outside(lattice: &Lattice, band: &[bool]) -> Vec<bool> {
    let [nx, ny, nz] = lattice.dims;
    let mut outside = vec![false; lattice.len()];
    let mut stack = Vec::new();
    let visit = |n: usize, outside: &mut Vec<bool>, stack: &mut Vec<usize>| {
        if !band[n] && !outside[n] {
            outside[n] = true;
            stack.push(n);
        }
    };
    for k in 0..nz {
        for j in 0..ny {
            for i in 0..nx {
                if i == 0 || j == 0 || k == 0 || i == nx - 1 || j == ny - 1 || k == nz - 1 {
                    visit(lattice.index(i, j, k), &mut outside, &mut stack);
                }
            }
        }
    }
    while let Some(n) = stack.pop() {
        let (i, j, k) = (n % nx, (n / nx) % ny, n / (nx * ny));
        if i > 0 {
            visit(n - 1, &mut outside, &mut stack);
        }
        if i + 1 < nx {
            visit(n + 1, &mut outside, &mut stack);
        }
        if j > 0 {
            visit(n - nx, &mut outside, &mut stack);
        }
        if j + 1 < ny {
            visit(n + nx, &mut outside, &mut stack);
        }
        if k > 0 {
            visit(n - nx * ny, &mut outside, &mut stack);
        }
        if k + 1 < nz {
            visit(n + nx * ny, &mut outside, &mut stack);
        }
    }
    outside
}
