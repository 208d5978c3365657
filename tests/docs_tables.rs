//! The closed-form worked values of `docs/pp_itsmc_robust.md` and
//! `docs/implicit_sta.md`, read from the docs and recomputed (issue #20).
//!
//! Each test finds its section by its heading (the sections carry
//! `<!-- numbers checked by: tests/docs_tables.rs -->`, which
//! `tests/python/test_docs_numbers.py` accepts only if this file names the
//! heading), finds each table by its header and each value by the words
//! printed before it, recomputes it with the crate's functions at the
//! stated parameters (Table I: a20 = 10, a40 = 200; Kp = 20; psi_inf =
//! 0.005; h = 1 ms) and asserts that the printed number is what the
//! computation rounds to at the printed precision: "0.9904" holds iff
//! |x - 0.9904| <= 5e-5, "142" iff |x - 142| <= 0.5; a figure printed
//! after "≈" only where the doc says it is approximate and it is checked
//! within 10 % (said where it is). Words ("no limit", "none", "→ 1") are
//! checked explicitly, each as its test says, and so are the parameters
//! and outcomes of the runs the docs describe ((I11), (I12)).

use std::path::Path;

use prescribed::control::implicit_sta::{
    estimated_spectral_radius, horizon_estimate_limit_matrix, horizon_limit_matrix,
    implicit_loop_matrix, implicit_surface_loop_matrix, implicit_surface_loop_matrix_estimate,
    implicit_surface_loop_matrix_horizon, implicit_surface_spectral_radius_delayed,
};
use prescribed::control::params::PpItsmcParams;
use prescribed::control::sampled_data::{
    critical_x, critical_x_closed_form, dead_band_noise, matrix_spectral_radius, r0, sigma_s,
};
use prescribed::control::surface_loop::{continuous_gain_limit, SurfaceLoop};

const H: f64 = 1e-3;
const KP: f64 = 20.0;
const A20: f64 = 10.0;
const A40: f64 = 200.0;
const ROBUST: &str = "docs/pp_itsmc_robust.md";
const IMPLICIT: &str = "docs/implicit_sta.md";

// ---------------------------------------------------------------- reading

fn read(doc: &str) -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(doc))
        .unwrap_or_else(|e| panic!("{doc}: {e}"))
}

/// The lines after the heading line `heading` up to the next heading
/// (outside fenced code). Panics if the doc has no such heading.
fn section(doc: &str, heading: &str) -> Vec<String> {
    let text = read(doc);
    let mut out = None;
    let mut fenced = false;
    for line in text.lines() {
        if line.starts_with("```") {
            fenced = !fenced;
        }
        let is_heading = line.starts_with('#') && !fenced;
        match (&mut out, is_heading) {
            (None, true) if line.trim() == heading => out = Some(Vec::new()),
            (Some(_), true) => break,
            (Some(v), false) => v.push(line.to_string()),
            _ => {}
        }
    }
    let body = out.unwrap_or_else(|| panic!("{doc}: no heading {heading:?}"));
    assert!(
        body.iter()
            .any(|l| l.contains("numbers checked by: tests/docs_tables.rs")),
        "{doc} {heading:?}: the section does not say it is checked here"
    );
    body
}

/// The section's prose (tables and fenced code left out), whitespace
/// collapsed, `**` removed.
fn prose(sec: &[String]) -> String {
    let mut fenced = false;
    let mut words = Vec::new();
    for l in sec {
        if l.starts_with("```") {
            fenced = !fenced;
            continue;
        }
        if fenced || l.trim_start().starts_with('|') {
            continue;
        }
        words.extend(l.split_whitespace().map(str::to_string));
    }
    words.join(" ").replace("**", "")
}

/// The table whose header row starts with `header` (cells, `**` removed;
/// header first, separator row dropped).
fn table(sec: &[String], header: &str) -> Vec<Vec<String>> {
    let mut rows: Vec<Vec<String>> = Vec::new();
    let mut found = false;
    for l in sec {
        let t = l.trim();
        if !t.starts_with('|') {
            if found {
                break;
            }
            continue;
        }
        if !found && !t.starts_with(header) {
            continue;
        }
        found = true;
        let cells: Vec<String> = t
            .trim_matches('|')
            .split('|')
            .map(|c| c.trim().replace("**", ""))
            .collect();
        if cells
            .iter()
            .all(|c| c.chars().all(|ch| ch == '-' || ch == ':'))
        {
            continue;
        }
        rows.push(cells);
    }
    assert!(rows.len() > 1, "no table with header {header:?}");
    rows
}

/// A printed number: its value and half its last digit. Accepts `0.9904`,
/// `−0.001`, `142`, `10⁴`, `10⁻³`, `5·10⁻³`, `1e-9`.
fn parse(printed: &str) -> (f64, f64) {
    let s = printed.trim().replace('−', "-");
    let sup = |c: char| "⁰¹²³⁴⁵⁶⁷⁸⁹".chars().position(|d| d == c);
    let (mant, exp) = if let Some(i) =
        s.find(['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹', '⁻'])
    {
        let (m, e) = s.split_at(i);
        let neg = e.starts_with('⁻');
        let n = e
            .chars()
            .filter_map(sup)
            .fold(0i32, |a, d| 10 * a + d as i32);
        let m = m
            .strip_suffix("10")
            .unwrap_or_else(|| panic!("{printed:?}"));
        let m = m.strip_suffix('·').unwrap_or(m);
        (
            if m.is_empty() { "1" } else { m }.to_string(),
            if neg { -n } else { n },
        )
    } else if let Some((m, e)) = s.split_once(['e', 'E']) {
        (
            m.to_string(),
            e.parse().unwrap_or_else(|_| panic!("{printed:?}")),
        )
    } else {
        (s.clone(), 0)
    };
    let decimals = mant.split_once('.').map_or(0, |(_, d)| d.len() as i32);
    let m: f64 = mant
        .parse()
        .unwrap_or_else(|_| panic!("not a number: {printed:?}"));
    let scale = 10f64.powi(exp);
    (m * scale, 0.5 * 10f64.powi(exp - decimals))
}

/// `printed` is `x` rounded at its printed precision.
fn rounds(printed: &str, x: f64, what: &str) {
    let (v, half) = parse(printed);
    assert!(
        (x - v).abs() <= half * (1.0 + 1e-9),
        "{what}: printed {printed}, computed {x}"
    );
}

/// The number printed right after `key` in `text` (after spaces and `≈`).
fn after(text: &str, key: &str) -> String {
    let i = text
        .find(key)
        .unwrap_or_else(|| panic!("not in the doc: {key:?}"))
        + key.len();
    let rest = text[i..].trim_start_matches([' ', '≈', '~']);
    let num: String = rest
        .chars()
        .take_while(|c| c.is_ascii_digit() || ".−-·⁰¹²³⁴⁵⁶⁷⁸⁹⁻".contains(*c))
        .collect();
    let num = num.trim_end_matches(['.', '·']).to_string();
    assert!(!num.is_empty(), "no number after {key:?}");
    num
}

/// The `n` numbers printed after `key` (separated by words and commas).
fn numbers_after(text: &str, key: &str, n: usize) -> Vec<String> {
    let mut rest = &text[text
        .find(key)
        .unwrap_or_else(|| panic!("not in the doc: {key:?}"))
        + key.len()..];
    let mut out = Vec::new();
    while out.len() < n {
        let i = rest
            .find(|c: char| c.is_ascii_digit())
            .unwrap_or_else(|| panic!("fewer than {n} numbers after {key:?}"));
        let num = after(&rest[i..], "");
        rest = &rest[i + num.len()..];
        out.push(num);
    }
    out
}

fn check_after(text: &str, key: &str, x: f64) {
    rounds(&after(text, key), x, key);
}

/// The numbers of a row's cell `φ = 10` or `10³` (a table header).
fn header_value(cell: &str) -> f64 {
    parse(cell.trim_start_matches("φ =").trim()).0
}

// ---------------------------------------------------------------- the loops

fn surface(b: f64, delay: usize, predicted: bool) -> SurfaceLoop {
    SurfaceLoop {
        kp: KP,
        alpha20: A20,
        alpha40: A40,
        h: H,
        plant_gain: b,
        delay,
        predicted,
        bandwidth: 10.0,
    }
}

/// The stable band of `PpItsmcRobust.surface_loop(1e-3, b, delay)` with the
/// default cap (0.8 x*(delay) / h) and phi0 = 1.
fn band(b: f64, delay: usize, predicted: bool) -> Vec<(f64, f64)> {
    let cap = 0.8 * critical_x(A20, A40, delay) / H;
    surface(b, delay, predicted).stable_phi(1.0, cap, 200)
}

/// The largest phi (on a geometric grid from 1 to 1e6, then bisected) below
/// which the loop is stable; `None`: stable on the whole grid.
fn first_unstable(radius: impl Fn(f64) -> f64) -> Option<f64> {
    first_unstable_from(1.0, radius)
}

/// [`first_unstable`] on a grid from `lo` (where the loop must be stable).
fn first_unstable_from(lo: f64, radius: impl Fn(f64) -> f64) -> Option<f64> {
    let n = 4000;
    let grid: Vec<f64> = (0..=n)
        .map(|k| lo * (1e6 / lo).powf(k as f64 / n as f64))
        .collect();
    let k = grid.iter().position(|&p| radius(p) >= 1.0)?;
    assert!(k > 0, "unstable at phi = {lo}");
    let (mut lo, mut hi) = (grid[k - 1], grid[k]);
    while hi - lo > 1e-9 * hi {
        let mid = 0.5 * (lo + hi);
        if radius(mid) >= 1.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Some(lo)
}

/// P(|N(0, 1)| >= z), by Simpson's rule on the density over [0, z].
fn two_sided_tail(z: f64) -> f64 {
    let n = 20_000;
    let f = |x: f64| (-0.5 * x * x).exp() / (2.0 * std::f64::consts::PI).sqrt();
    let dx = z / n as f64;
    let mut s = f(0.0) + f(z);
    for i in 1..n {
        s += f(i as f64 * dx) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    1.0 - 2.0 * s * dx / 3.0
}

// ---------------------------------------------------------------- pp_itsmc_robust.md

#[test]
fn robust_the_sampled_data_limit() {
    let p = prose(&section(ROBUST, "### The sampled-data limit"));
    check_after(
        &p,
        "φ* = α20 / (α40 h) =",
        critical_x_closed_form(A20, A40) / H,
    );
    // Table I: the two quadratics have no real root.
    let t1 = PpItsmcParams::default();
    assert_eq!((t1.alpha20, t1.alpha40, t1.kp), (A20, A40, KP), "Table I");
    let (a20, a40) = (t1.alpha20, t1.alpha40);
    assert!(4.0 * a20 * a20 - 16.0 * a40 < 0.0 && a20 * a20 - 8.0 * a40 < 0.0);
    assert!(p.contains("have no real root"));
    check_after(&p, "(scan + bisection): φ* =", critical_x(A20, A40, 1) / H);
    check_after(&p, "(1 ms delay),", critical_x(A20, A40, 2) / H);
    check_after(&p, "(2 ms),", critical_x(A20, A40, 3) / H);
}

#[test]
fn robust_the_noise_the_sliding_variable_sees() {
    let p = prose(&section(ROBUST, "### The noise the sliding variable sees"));
    let t1 = PpItsmcParams::default();
    let (kp, psi, ds) = (t1.kp, t1.psi_inf[0], t1.delta_s);
    let r = r0(t1.delta_l, t1.delta_u);
    check_after(&p, "(=", r);
    check_after(&p, "σq = 1 µrad → σs =", sigma_s(kp, r, psi, 1e-6, 0.0));
    check_after(
        &p,
        "σq̇ = 100 µrad/s → σs =",
        sigma_s(kp, r, psi, 0.0, 100e-6),
    );
    check_after(&p, "against δs =", ds);
    let (nq, nqd) = dead_band_noise(kp, r, psi, ds, 1.0);
    check_after(&p, "σq = δs ψ∞ / (z r0 Kp) =", nq / 1e-6);
    check_after(&p, "σq̇ = δs ψ∞/(z r0) =", nqd / 1e-6);
}

#[test]
fn robust_a_real_encoder() {
    let p = prose(&section(ROBUST, "### A real encoder"));
    let delta = 2.0 * std::f64::consts::PI / 2f64.powi(17);
    assert!(p.contains("A 17-bit encoder") && p.contains("Δ = 2π/2¹⁷"));
    check_after(&p, "Δ = 2π/2¹⁷ =", delta / 1e-6);
    check_after(&p, "σq = Δ/√12 =", delta / 12f64.sqrt() / 1e-6);
}

#[test]
fn robust_a_heavier_plant_with_a_delay() {
    let sec = section(ROBUST, "### A heavier plant with a delay");
    let p = prose(&sec);
    let bstar = |phi: f64| continuous_gain_limit(KP, A20, A40, phi);
    // b*(phi) = 2 phi / ((2 + phi)(1 + phi)) with Table I.
    for phi in [0.5, 1.0, 3.0, 12.0] {
        let closed = 2.0 * phi / ((2.0 + phi) * (1.0 + phi));
        assert!((bstar(phi) - closed).abs() < 1e-12);
    }
    assert!(p.contains("b*(φ) = 2φ/((2 + φ)(1 + φ)):"));
    check_after(&p, "b*(φ) = 2φ/((2 + φ)(1 + φ)):", bstar(1.0));
    assert!(p.contains("at φ = 1, at most"));
    let max = (0..=100_000)
        .map(|k| bstar(0.5 + 2.0 * k as f64 / 100_000.0))
        .fold(0.0, f64::max);
    check_after(&p, "at φ = 1, at most", max);
    assert!(p.contains("(φ = √2)"));
    assert!((bstar(2f64.sqrt()) - max).abs() < 1e-9);
    check_after(&p, "(φ = √2),", bstar(12.0));
    assert!(p.contains("at φ = 12."));
    // The band table: b, then 0 ms, 1 ms not predicted / predicted, 2 ms ...
    let t = table(
        &sec,
        "| b (model / plant inertia) | 0 ms | 1 ms, not predicted",
    );
    let columns = [(0, false), (1, false), (1, true), (2, false), (2, true)];
    assert_eq!(t[0].len(), 1 + columns.len());
    for row in &t[1..] {
        let b = parse(row[0].split_whitespace().next().unwrap()).0;
        for (cell, &(d, pr)) in row[1..].iter().zip(&columns) {
            let got = band(b, d, pr);
            let what = format!("b {b} delay {d} predicted {pr}: {got:?} vs {cell:?}");
            if cell == "none" {
                assert!(got.is_empty(), "{what}");
                continue;
            }
            let printed: Vec<&str> = cell.split('∪').map(str::trim).collect();
            assert_eq!(printed.len(), got.len(), "{what}");
            for (iv, (lo, hi)) in printed.iter().zip(&got) {
                let (a, z) = iv
                    .trim_matches(['[', ']'])
                    .split_once(',')
                    .unwrap_or_else(|| panic!("{what}"));
                rounds(a, *lo, &what);
                rounds(z, *hi, &what);
            }
        }
    }
    // "(upper ends: the cap 0.8 φ*(d); near b = 0.35 and φ ≈ 1–2 the
    // spectral radius is within 2·10⁻⁴ of 1)": a bound, over phi in [1, 2]
    // for the cells with pieces.
    assert!(
        p.contains("the cap 0.8 φ*(d); near b = 0.35 and φ ≈ 1–2 the spectral radius is within")
    );
    let bound = parse(&after(&p, "the spectral radius is within")).0;
    assert!(p.contains(&format!(
        "is within {} of 1",
        after(&p, "the spectral radius is within")
    )));
    for (d, pr) in [(1, false), (1, true), (2, false)] {
        let worst = (0..=200)
            .map(|k| (surface(0.35, d, pr).spectral_radius(1.0 + k as f64 / 200.0) - 1.0).abs())
            .fold(0.0, f64::max);
        assert!(worst <= bound, "b 0.35 d {d} {pr}: {worst}");
    }
}

#[test]
fn robust_the_loops_sensing_and_actuation() {
    let p = prose(&section(
        ROBUST,
        "## 2. The loop's sensing and actuation (`LoopConfig`)",
    ));
    // sigma_qd = sigma_q (beta / h) sqrt(2 / (2 - beta)) at 50 Hz, 1 ms, 17 bits.
    let sq = 2.0 * std::f64::consts::PI / 2f64.powi(17) / 12f64.sqrt();
    let beta = 1.0 - (-2.0 * std::f64::consts::PI * 50.0 * H).exp();
    let sqd = sq * beta / H * (2.0 / (2.0 - beta)).sqrt();
    assert!(p.contains("at 50 Hz, 1 ms: σq̇ =") && p.contains("mrad/s for a 17-bit encoder"));
    check_after(&p, "at 50 Hz, 1 ms: σq̇ =", sqd / 1e-3);
}

#[test]
fn robust_the_fixes() {
    let p = prose(&section(
        ROBUST,
        "## 3. The fixes (`src/control/pp_itsmc_robust.rs`)",
    ));
    let t1 = PpItsmcParams::default();
    // 1c: Routh's floor at phi0 = 1.
    check_after(&p, "(Routh),", continuous_gain_limit(KP, A20, A40, 1.0));
    // 1c: the floor is the lower edge of the delay-free band for b_min.
    let floor = |b: f64| band(b, 0, false)[0].0;
    check_after(&p, "b_min = 0.28 gives φf =", floor(0.28));
    check_after(&p, ", 0.25 gives", floor(0.25));
    assert!(p.contains("0.35 and above give φ0 = 1"));
    for b in [0.35, 0.5, 1.0, 2.0] {
        assert_eq!(floor(b), 1.0, "b {b}");
    }
    // The band's lower edge at b = 0.28: without delay, 1 and 2 ms predicted.
    check_after(&p, "the lower edge is", band(0.28, 0, false)[0].0);
    check_after(
        &p,
        "the lower edge is 4.1 without delay,",
        band(0.28, 1, true)[0].0,
    );
    check_after(&p, "without delay, 3.8 and", band(0.28, 2, true)[0].0);
    // 2: z = 3, Gaussian noise alone crosses the band on 0.27 % of the steps.
    check_after(
        &p,
        "With z = 3, Gaussian noise alone crosses the band on",
        100.0 * two_sided_tail(3.0),
    );
    // 4: the slow mode -KI1 / Kp and its time scale.
    check_after(&p, "the slow mode λ ≈ −KI1/Kp =", -t1.ki1 / t1.kp);
    check_after(&p, "for ~", t1.kp / t1.ki1);
    // 6: the offset h d abar / psi_inf for abar = 50 rad/s^2, d = 2.
    assert!(p.contains("offset of h d ā/ψ∞ (20 for ā = 50 rad/s², d = 2)"));
    check_after(&p, "offset of h d ā/ψ∞ (", H * 2.0 * 50.0 / t1.psi_inf[0]);
}

#[test]
fn robust_without_the_phi_cap() {
    let p = prose(&section(
        ROBUST,
        "## 8. Without the φ cap: an implicit reaching law (issue #19, point 4)",
    ));
    assert!(p.contains(
        "(Kp = 20, Table I, 1 ms) it keeps b = 0.28 and b = 1 stable from the Routh floor up to φ = 10⁴. \
         That holds with no delay, and with 1 or 2 ms under fix 6's predictor."
    ));
    // "The explicit law leaves its band at φ = 44.4 (b = 0.28) and 50.0 (b = 1)
    // without delay, and with the predictor at 98.5 and 68.5 (b = 0.28) and at
    // 50.0 and 50.5 (b = 1), with 1 and 2 ms."
    let key = "The explicit law leaves its band at φ =";
    let printed = numbers_after(&p, key, 9);
    assert!(p.contains(&format!(
        "{key} {} (b = 0.28) and {} (b = 1) without delay, and with the predictor at {} and {} (b = 0.28) \
         and at {} and {} (b = 1), with 1 and 2 ms.",
        printed[0], printed[2], printed[4], printed[5], printed[7], printed[8]
    )));
    let explicit_edges = [
        (&printed[0], 0.28, 0, false),
        (&printed[2], 1.0, 0, false),
        (&printed[4], 0.28, 1, true),
        (&printed[5], 0.28, 2, true),
        (&printed[7], 1.0, 1, true),
        (&printed[8], 1.0, 2, true),
    ];
    for (s, b, d, pred) in explicit_edges {
        let sl = surface(b, d, pred);
        let lo = band(b, d, pred)[0].0;
        let edge = first_unstable_from(lo * 1.001, |phi| sl.spectral_radius(phi)).unwrap();
        rounds(s, edge, &format!("explicit b {b} d {d}"));
    }
    let cases = [(0, false), (1, true), (2, true)];
    for b in [0.28, 1.0] {
        // From the first phi above Routh's floor (on a grid) up to 1e4.
        let floor = (0..=4000)
            .map(|k| 10f64.powf(4.0 * k as f64 / 4000.0))
            .find(|&phi| b > continuous_gain_limit(KP, A20, A40, phi))
            .unwrap();
        for (d, pred) in cases {
            let implicit = |phi: f64| {
                if d == 0 {
                    matrix_spectral_radius(&implicit_surface_loop_matrix(KP, A20, A40, H, b, phi))
                } else {
                    implicit_surface_spectral_radius_delayed(&surface(b, d, pred), phi)
                }
            };
            for k in 0..=400 {
                let phi = floor * (1e4 / floor).powf(k as f64 / 400.0);
                let r = implicit(phi);
                assert!(r < 1.0, "implicit b {b} d {d} phi {phi}: {r}");
            }
        }
    }
    // Not predicted, on the model: between 10² and 10³ at 1 ms, 20 and 50 at 2 ms.
    assert!(p.contains(
        "A delay that is not predicted brings a limit back: on the model it lies between φ = 10² and 10³ \
         at 1 ms, and between 20 and 50 at 2 ms."
    ));
    let model = |d: usize| {
        let sl = surface(1.0, d, false);
        first_unstable(|phi| implicit_surface_spectral_radius_delayed(&sl, phi)).unwrap()
    };
    assert!((100.0..1000.0).contains(&model(1)), "{}", model(1));
    assert!((20.0..50.0).contains(&model(2)), "{}", model(2));
    // The estimate variant: stable at high phi only for b < 4/3.
    assert!(p.contains("it is stable at high φ only for b < 4/3"));
    assert!(estimated_spectral_radius(A20, A40, 1e6 * H, 1.3) < 1.0);
    assert!(estimated_spectral_radius(A20, A40, 1e6 * H, 1.34) > 1.0);
}

// ---------------------------------------------------------------- implicit_sta.md

#[test]
fn implicit_the_explicit_limit() {
    let p = prose(&section(
        IMPLICIT,
        "# Implicit discretisation of the adaptive super-twisting reaching law",
    ));
    check_after(&p, "which is", critical_x_closed_form(A20, A40) / H);
    assert!(p.contains("with Table I at 1 ms"));
}

#[test]
fn implicit_the_derivation() {
    let sec = section(IMPLICIT, "## Derivation");
    let p = prose(&sec);
    let imp = |phi: f64, b: f64, d: usize, pred: bool| {
        matrix_spectral_radius(&implicit_loop_matrix(A20, A40, phi * H, b, d, pred))
    };

    // (I8)
    check_after(
        &p,
        "The explicit loop loses stability at φ =",
        critical_x_closed_form(A20, A40) / H,
    );
    check_after(&p, "has spectral radius", imp(50.0, 1.0, 0, false));
    assert!(p.contains("at φ = 50,"));
    check_after(&p, "at φ = 50,", imp(100.0, 1.0, 0, false));
    assert!(p.contains("at φ = 50, 0.5 at 100, and tends to 0 as φ → ∞"));
    assert!(imp(1e9, 1.0, 0, false) < 1e-3);

    // (I9): a grid of phi from 1 to 1e6, b from 0.2 to 1.8, d <= 3, predicted.
    assert!(p.contains("stable on a grid of φ from 1 to 10⁶ for b from 0.2 to 1.8 with d ≤ 3"));
    for d in 0..=3 {
        for kb in 0..=16 {
            let b = 0.2 + 0.1 * kb as f64;
            for k in 0..=120 {
                let phi = 10f64.powf(6.0 * k as f64 / 120.0);
                assert!(imp(phi, b, d, true) < 1.0, "b {b} d {d} phi {phi}");
            }
        }
    }
    // "b = 1.9 with 3 periods reaches radius 1.004 at φ ≈ 65": its largest
    // radius over phi (≈: within 10 %).
    let (arg, peak) = (0..=6000)
        .map(|k| 10f64.powf(6.0 * k as f64 / 6000.0))
        .map(|phi| (phi, imp(phi, 1.9, 3, true)))
        .fold((0.0, 0.0), |a, b| if b.1 > a.1 { b } else { a });
    check_after(&p, "b = 1.9 with 3 periods reaches radius", peak);
    let at = parse(&after(
        &p,
        &format!(
            "reaches radius {} at φ ≈",
            after(&p, "b = 1.9 with 3 periods reaches radius")
        ),
    ))
    .0;
    assert!(
        (arg - at).abs() <= 0.1 * at,
        "largest radius at phi {arg}, printed {at}"
    );

    // (I9)'s table of spectral radii.
    let t = table(&sec, "| b | d, predicted | φ = 10 |");
    let phis: Vec<f64> = t[0][2..].iter().map(|c| header_value(c)).collect();
    for row in &t[1..] {
        let b = parse(&row[0]).0;
        let (d, pred) = match row[1].as_str() {
            "0" => (0, false),
            s => {
                let (d, yes) = s.split_once(", ").unwrap();
                assert_eq!(yes, "yes");
                (d.parse().unwrap(), true)
            }
        };
        for (cell, &phi) in row[2..].iter().zip(&phis) {
            let r = imp(phi, b, d, pred);
            if d == 0 {
                // "d = 0 is the same with or without prediction"
                assert_eq!(r, imp(phi, b, 0, true));
            }
            let what = format!("(I9) b {b} d {d} phi {phi}");
            if cell == "→ 1" {
                // Below 1, and tending to it: 1 - r shrinks with phi.
                assert!(r < 1.0 && 1.0 - r < 1e-3, "{what}: {r}");
                assert!(1.0 - imp(10.0 * phi, b, d, pred) < 1.0 - r, "{what}");
            } else {
                rounds(cell, r, &what);
            }
        }
    }

    // The largest stable phi on the model (b = 1).
    let t = table(&sec, "| delay | explicit (`sampled_data`) |");
    for row in &t[1..] {
        let d = match row[0].as_str() {
            "0" => 0,
            s => s.strip_suffix(" ms").unwrap().parse().unwrap(),
        };
        rounds(
            &row[1],
            critical_x(A20, A40, d) / H,
            &format!("explicit d {d}"),
        );
        for (cell, pred) in [(&row[2], false), (&row[3], true)] {
            let what = format!("implicit d {d} predicted {pred}");
            let edge = first_unstable(|phi| imp(phi, 1.0, d, pred));
            match cell.as_str() {
                "no limit" => assert!(edge.is_none(), "{what}: {edge:?}"),
                "no limit, but the radius → 1 (marginal)" => {
                    assert!(edge.is_none(), "{what}: {edge:?}");
                    let r = imp(1e6, 1.0, d, pred);
                    assert!(
                        1.0 - r < 1e-3 && 1.0 - imp(1e5, 1.0, d, pred) > 1.0 - r,
                        "{what}: {r}"
                    );
                }
                s => rounds(s, edge.unwrap_or_else(|| panic!("{what}: no limit")), &what),
            }
        }
    }
    // b = 0.5: stable for every phi up to 2 ms, 38.3 with 3 ms; b = 1.5: 52.9, 22.2, 14.1.
    assert!(p.contains("Without prediction, b = 0.5 is stable for every φ up to 2 ms"));
    for d in 0..=2 {
        assert!(
            first_unstable(|phi| imp(phi, 0.5, d, false)).is_none(),
            "b 0.5 d {d}"
        );
    }
    let edge = |b: f64, d: usize| first_unstable(|phi| imp(phi, b, d, false)).unwrap();
    check_after(&p, "and loses stability at φ =", edge(0.5, 3));
    assert!(p.contains("with 3 ms; b = 1.5 at"));
    let printed = numbers_after(&p, "with 3 ms; b = 1.5 at", 3);
    for (d, s) in (1..=3).zip(&printed) {
        rounds(s, edge(1.5, d), &format!("b 1.5 d {d}"));
    }

    // (I14): the delay-free surface loop.
    let t = table(&sec, "| b | law | φ = 1 |");
    let phis: Vec<f64> = t[0][2..].iter().map(|c| header_value(c)).collect();
    for row in &t[1..] {
        let b = parse(&row[0]).0;
        for (cell, &phi) in row[2..].iter().zip(&phis) {
            let r = match row[1].as_str() {
                "explicit" => surface(b, 0, false).spectral_radius(phi),
                "implicit" => {
                    matrix_spectral_radius(&implicit_surface_loop_matrix(KP, A20, A40, H, b, phi))
                }
                s => panic!("law {s:?}"),
            };
            rounds(cell, r, &format!("(I14) b {b} {} phi {phi}", row[1]));
        }
    }
    check_after(&p, "with b*(1) =", continuous_gain_limit(KP, A20, A40, 1.0));
    check_after(&p, "e^{−Kp h} =", (-KP * H).exp());
    assert!(p.contains("The explicit law leaves the band at φ ≈ 50"));

    // (I14) with a delay.
    let t = table(&sec, "| b | delay | predicted | law |");
    let phis: Vec<f64> = t[0][4..].iter().map(|c| header_value(c)).collect();
    for row in &t[1..] {
        let b = parse(&row[0]).0;
        let d: usize = row[1].strip_suffix(" ms").unwrap().parse().unwrap();
        let pred = match row[2].as_str() {
            "fix 6" => true,
            "no" => false,
            s => panic!("{s:?}"),
        };
        let sl = surface(b, d, pred);
        for (cell, &phi) in row[4..].iter().zip(&phis) {
            let r = match row[3].as_str() {
                "explicit" => sl.spectral_radius(phi),
                "implicit" => implicit_surface_spectral_radius_delayed(&sl, phi),
                s => panic!("law {s:?}"),
            };
            rounds(
                cell,
                r,
                &format!("(I14) b {b} d {d} {pred} {} phi {phi}", row[3]),
            );
        }
    }
    check_after(&p, "e^{−10h} =", (-10.0 * H).exp());

    // The offset h max|w| for w = 5 sin 7t at 1 ms.
    assert!(p.contains("With w = 5 sin 7t the steady |s| is h·max|w| ="));
    check_after(
        &p,
        "With w = 5 sin 7t the steady |s| is h·max|w| =",
        H * 5.0,
    );
    assert!(p.contains("(φ = 20 < φ*)") && 20.0 < critical_x_closed_form(A20, A40) / H);

    // (I13): stable iff 0 < b < 4/3, and its table.
    for b in [0.1, 0.5, 1.0, 1.3, 1.33] {
        assert!(
            estimated_spectral_radius(A20, A40, 1e6 * H, b) < 1.0,
            "b {b}"
        );
    }
    assert!(estimated_spectral_radius(A20, A40, 1e6 * H, 1.34) > 1.0);
    let t = table(&sec, "| b | φ = 10 | 50 |");
    let phis: Vec<f64> = t[0][1..].iter().map(|c| header_value(c)).collect();
    for row in &t[1..] {
        let b = parse(&row[0]).0;
        for (cell, &phi) in row[1..].iter().zip(&phis) {
            rounds(
                cell,
                estimated_spectral_radius(A20, A40, phi * H, b),
                &format!("(I13) b {b} phi {phi}"),
            );
        }
    }
}

/// (I15): the horizon's limit loop and the surface loop with the told delay
/// apart from the true one.
#[test]
fn implicit_the_horizon() {
    let sec = section(IMPLICIT, "## Derivation");
    let p = prose(&sec);
    // The limit loop, told d = 2.
    let t = table(&sec, "| N | b | d′ = 0 |");
    for row in &t[1..] {
        let n = parse(&row[0]).0;
        let b = parse(&row[1]).0;
        for (d_true, cell) in row[2..].iter().enumerate() {
            let r = matrix_spectral_radius(&horizon_limit_matrix(n, b, 2, d_true));
            if cell == "0 (λ³ = 0)" {
                // The telescoped equation N l^3 - (N - 1) l^2 - (1 - b) = 0 is
                // l^3 = 0 for N = 1, b = 1: a triple root at 0, which the
                // eigenvalue solver finds only to about eps^(1/3).
                assert!(n == 1.0 && b == 1.0 && d_true == 2 && r < 1e-3, "{r}");
                continue;
            }
            rounds(cell, r, &format!("(I15) limit N {n} b {b} d' {d_true}"));
        }
    }
    // The surface loop, told 2 ms and predicted by fix 6.
    let t = table(&sec, "| b | true delay | law |");
    let phis: Vec<f64> = t[0][3..].iter().map(|c| header_value(c)).collect();
    for row in &t[1..] {
        let b = parse(&row[0]).0;
        let d: usize = row[1].strip_suffix(" ms").unwrap().parse().unwrap();
        let sl = surface(b, 2, true);
        for (cell, &phi) in row[3..].iter().zip(&phis) {
            let r = match row[2].as_str() {
                "explicit" => matrix_spectral_radius(&sl.matrix_at_delay(phi, d)),
                "implicit" => {
                    matrix_spectral_radius(&implicit_surface_loop_matrix_horizon(&sl, phi, 1.0, d))
                }
                "implicit, N = 3" => {
                    matrix_spectral_radius(&implicit_surface_loop_matrix_horizon(&sl, phi, 3.0, d))
                }
                s => panic!("law {s:?}"),
            };
            rounds(cell, r, &format!("(I15) b {b} d {d} {} phi {phi}", row[2]));
        }
    }
    // The prose: the explicit law at its cap.
    let exp40 =
        |b: f64, d: usize| matrix_spectral_radius(&surface(b, 2, true).matrix_at_delay(40.0, d));
    assert!(
        p.contains("The explicit law at its cap (φ = 40) is stable on the model from 0 to 2 ms")
    );
    for d in 0..=2 {
        assert!(exp40(1.0, d) < 1.0, "d {d}");
    }
    check_after(&p, "but not with 3 ms (", exp40(1.0, 3));
    assert!(exp40(2.0, 0) < 1.0);
    check_after(&p, "only without delay (", exp40(2.0, 1));
    // The stability grid itself is asserted in tests/implicit_horizon.rs
    // (a_horizon_of_d_plus_one_keeps_a_bounded_delay_stable).
    assert!(
        p.contains("(a grid of 19 gains and\n61 values of φ)")
            || p.contains("(a grid of 19 gains and 61 values of φ)")
    );
}

/// (I16): the estimate's run on the nominal map, the bandwidth table through
/// the surface loop with the estimate (`implicit_surface_loop_matrix_estimate`;
/// "none": the horizon's loop alone) on the box the prose states, the rule
/// read off it and its margin, the phi -> inf limit loop
/// (`horizon_estimate_limit_matrix`), and the numpy tool's JSON against the
/// printed table.
#[test]
fn implicit_the_estimate_for_the_horizon() {
    use prescribed::control::implicit_sta::{filtered_estimate, implicit_step_horizon};
    use prescribed::control::AdaptiveSuperTwisting;
    let sec = section(IMPLICIT, "## A disturbance estimate for the horizon (I16)");
    let p = prose(&sec);
    // (I13)'s raw estimate: its limit loop (beta = 1, N = 1, no delay) is
    // stable iff b < 4/3.
    assert!(p.contains("Raw, that estimate is stable at large φ only for b < 4/3."));
    let raw = |b: f64| matrix_spectral_radius(&horizon_estimate_limit_matrix(1.0, b, 0, 0, 1.0));
    assert!(raw(0.05) < 1.0 && raw(4.0 / 3.0 - 1e-3) < 1.0 && raw(4.0 / 3.0 + 1e-3) > 1.0);
    // The run on the nominal map s' = -u + w, held over each period.
    let key = "The test runs the nominal map with w =";
    let v = numbers_after(&p, key, 5);
    assert!(p.contains(&format!(
        "{key} {}, φ = {}, H = {} ms and ω_w = {}/s: s ends below {} with the estimate and at \
         H w without it",
        v[0], v[1], v[2], v[3], v[4]
    )));
    let [w, phi, big_h, wb, tol] = [0, 1, 2, 3, 4].map(|k| parse(&v[k]).0);
    let big_h = big_h * 1e-3;
    let law = AdaptiveSuperTwisting::new(10.0, A20, 30.0, A40, 30.0, 0.01).unwrap();
    let beta = 1.0 - (-wb * H).exp();
    for estimate in [false, true] {
        let (mut s, mut z, mut w_est, mut prev) = (0.2, 0.0, 0.0, None);
        for _ in 0..20_000 {
            if let (true, Some((sp, up))) = (estimate, prev) {
                w_est = filtered_estimate(w_est, s, sp, up, H, beta);
            }
            let st = implicit_step_horizon(s, z, H, big_h, &law.gains(phi), w_est);
            prev = Some((s, st.u));
            z = st.z_next;
            s += H * (w - st.u);
        }
        let off = if estimate { s } else { s - big_h * w };
        assert!(off.abs() < tol, "estimate {estimate}: s = {s}");
    }
    // The box.
    let key = "Told 2 ms and predicted by fix 6, with N =";
    let n = parse(&after(&p, key)).0;
    let b_box = numbers_after(&p, "the largest spectral radius over the plant gains", 6);
    let d_box = numbers_after(&p, "the true delays", 2);
    let phi_box = numbers_after(&p, &format!("{} to {} ms and", d_box[0], d_box[1]), 3);
    assert!(p.contains(&format!(
        "{key} {n}, the largest spectral radius over the plant gains {}, {}, {}, {}, {} and {}, \
         the true delays {} to {} ms and {} values of φ from {} to {} (geometric) is:",
        b_box[0],
        b_box[1],
        b_box[2],
        b_box[3],
        b_box[4],
        b_box[5],
        d_box[0],
        d_box[1],
        phi_box[0],
        phi_box[1],
        phi_box[2]
    )));
    let b_box: Vec<f64> = b_box.iter().map(|c| parse(c).0).collect();
    let d_box = parse(&d_box[0]).0 as usize..=parse(&d_box[1]).0 as usize;
    let (count, lo, hi) = (
        parse(&phi_box[0]).0 as usize,
        parse(&phi_box[1]).0,
        parse(&phi_box[2]).0,
    );
    let phis: Vec<f64> = (0..count)
        .map(|k| lo * (hi / lo).powf(k as f64 / (count - 1) as f64))
        .collect();
    // None: the horizon alone; a bandwidth: the estimate at beta = 1 - e^{-wb h}.
    let worst = |wb: Option<f64>| {
        let mut worst: f64 = 0.0;
        for &b in &b_box {
            let sl = surface(b, 2, true);
            for d in d_box.clone() {
                for &phi in &phis {
                    let m = match wb {
                        None => implicit_surface_loop_matrix_horizon(&sl, phi, n, d),
                        Some(wb) => implicit_surface_loop_matrix_estimate(
                            &sl,
                            phi,
                            n,
                            d,
                            1.0 - (-wb * H).exp(),
                        ),
                    };
                    worst = worst.max(matrix_spectral_radius(&m));
                }
            }
        }
        worst
    };
    let t = table(&sec, "| ω_w (1/s) |");
    assert_eq!(t[0][1], "none");
    assert_eq!(t[1][0], "largest radius");
    let mut tried = Vec::new();
    for (head, cell) in t[0][1..].iter().zip(&t[1][1..]) {
        let wb = (head != "none").then(|| parse(head).0);
        let r = worst(wb);
        rounds(cell, r, &format!("(I16) largest radius at {head}"));
        if let Some(wb) = wb {
            tried.push((wb, r));
        }
    }
    // The rule: the fastest bandwidth tried that keeps the box stable.
    assert!(p.contains(
        "\"None\" is the horizon alone: with `estimate_bandwidth = 0` the controller has no \
         estimate."
    ));
    let key = "The rule takes the fastest bandwidth tried that keeps the box stable: ω_w =";
    let rule = parse(&after(&p, key)).0;
    let fastest = tried
        .iter()
        .filter(|x| x.1 < 1.0)
        .map(|x| x.0)
        .fold(0.0, f64::max);
    assert_eq!(rule, fastest);
    assert!(p.contains(&format!("{key} {rule}/s (β =")));
    check_after(&p, &format!("{key} {rule}/s (β ="), 1.0 - (-rule * H).exp());
    assert!(p.contains(&format!(
        "{key} {rule}/s (β = {} at 1 ms).",
        after(&p, &format!("{key} {rule}/s (β ="))
    )));
    let key = "The margin is thin:";
    let wb_next = parse(&after(&p, key)).0;
    let next_tried = tried
        .iter()
        .map(|x| x.0)
        .filter(|&x| x > rule)
        .fold(f64::INFINITY, f64::min);
    assert!(rule < wb_next && wb_next < next_tried);
    let at_next = worst(Some(wb_next));
    assert!(at_next > 1.0);
    check_after(&p, &format!("{key} {}/s gives", after(&p, key)), at_next);
    assert!(p.contains(&format!(
        "Both figures, N = {n} and {rule}/s, come from the design's 2 ms"
    )));
    // The limit loop, told 2, horizon N.
    let key = "In the φ → ∞ limit loop of (I15) (`horizon_estimate_limit_matrix`,";
    let g = numbers_after(&p, key, 5);
    assert!(p.contains(&format!(
        "{key} {} plant gains from {} to {}, true delays {} to {}) the same construction gives",
        g[0], g[1], g[2], g[3], g[4]
    )));
    let (count, lo, hi) = (parse(&g[0]).0 as usize, parse(&g[1]).0, parse(&g[2]).0);
    let gains: Vec<f64> = (0..count)
        .map(|k| lo + (hi - lo) * k as f64 / (count - 1) as f64)
        .collect();
    let d_lim = parse(&g[3]).0 as usize..=parse(&g[4]).0 as usize;
    let key = "the same construction gives";
    let l = numbers_after(&p, key, 4);
    assert!(p.contains(&format!(
        "{key} {} at β = {} and {} at β = {}.",
        l[0], l[1], l[2], l[3]
    )));
    let limit = |beta: f64| {
        let mut worst: f64 = 0.0;
        for &b in &gains {
            for d in d_lim.clone() {
                worst = worst.max(matrix_spectral_radius(&horizon_estimate_limit_matrix(
                    n, b, 2, d, beta,
                )));
            }
        }
        worst
    };
    rounds(
        &l[0],
        limit(parse(&l[1]).0),
        "(I16) limit at the first beta",
    );
    rounds(
        &l[2],
        limit(parse(&l[3]).0),
        "(I16) limit at the second beta",
    );
    // beta = 0 holds the estimate: the horizon's spectrum with 0, 0 and 1 (one case here;
    // every case in tests/implicit_estimate.rs).
    assert!(p.contains(
        "with β = 0 (the estimate held) its spectrum is \
         `implicit_surface_loop_matrix_horizon`'s with 0, 0 and 1"
    ));
    let sl = surface(1.0, 2, true);
    let mut with: Vec<f64> = implicit_surface_loop_matrix_estimate(&sl, 60.0, n, 1, 0.0)
        .complex_eigenvalues()
        .iter()
        .map(|l| l.norm())
        .collect();
    let mut without: Vec<f64> = implicit_surface_loop_matrix_horizon(&sl, 60.0, n, 1)
        .complex_eigenvalues()
        .iter()
        .map(|l| l.norm())
        .collect();
    without.extend([0.0, 0.0, 1.0]);
    with.sort_by(f64::total_cmp);
    without.sort_by(f64::total_cmp);
    assert!(
        with.iter().zip(&without).all(|(a, b)| (a - b).abs() < 1e-6),
        "{with:?} {without:?}"
    );
    // The numpy tool's JSON prints the same table and the same two limits to
    // its 4 decimals (one `"key": value` per line, json.dumps(indent=1)).
    assert!(p.contains("and gives the same radii to its 4 decimals"));
    let json = read("results/analysis/horizon_estimate_limit.json");
    let kv: Vec<(&str, &str)> = json
        .lines()
        .filter_map(|l| {
            let (k, v) = l.trim().trim_end_matches(',').split_once("\": ")?;
            Some((k.trim_start_matches('"'), v))
        })
        .collect();
    for (head, cell) in t[0][2..].iter().zip(&t[1][2..]) {
        let row = kv
            .windows(4)
            .find(|x| {
                x[1].0 == "bandwidth" && parse(x[1].1).0 == parse(head).0 && parse(x[0].1).0 == n
            })
            .unwrap_or_else(|| panic!("no JSON row for {head}/s"));
        assert_eq!(row[3].0, "worst_radius");
        assert_eq!(
            format!("{:.4}", parse(row[3].1).0),
            *cell,
            "JSON at {head}/s"
        );
    }
    for (printed, beta) in [(&l[0], &l[1]), (&l[2], &l[3])] {
        let row = kv
            .windows(3)
            .find(|x| {
                x[0].0 == "N"
                    && parse(x[0].1).0 == n
                    && x[1].0 == "beta"
                    && parse(x[1].1).0 == parse(beta).0
                    && x[2].0 == "worst_radius_true_delay_0_to_3"
            })
            .unwrap_or_else(|| panic!("no JSON limit row for beta {beta}"));
        assert_eq!(
            format!("{:.4}", parse(row[2].1).0),
            *printed,
            "JSON limit at beta {beta}"
        );
    }
}

// ---------------------------------------------------------------- the checker itself

#[test]
fn a_printed_number_is_what_the_computation_rounds_to() {
    assert_eq!(parse("0.9904"), (0.9904, 0.5e-4));
    assert_eq!(parse("142").1, 0.5);
    assert_eq!(parse("10⁴").0, 1e4);
    assert_eq!(parse("10⁻³").0, 1e-3);
    let (v, half) = parse("5·10⁻³");
    assert!((v - 5e-3).abs() < 1e-18 && (half - 0.5e-3).abs() < 1e-18);
    assert_eq!(parse("−0.001").0, -0.001);
    rounds("0.9904", 0.99044, "inside");
    assert!(std::panic::catch_unwind(|| rounds("0.9904", 0.99046, "outside")).is_err());
    assert!(std::panic::catch_unwind(|| rounds("142", 142.6, "outside")).is_err());
    assert_eq!(after("radius 0.707 at φ = 50, 0.5 at", "radius"), "0.707");
    assert!((two_sided_tail(1.96) - 0.05).abs() < 1e-4);
}

#[test]
fn robust_why_levant_needs_the_floor() {
    use prescribed::closed_loop::LoopConfig;
    use prescribed::sensing::differentiator::QdEstimator;
    use prescribed::sensing::encoder::EncoderCounts;
    let p = prose(&section(
        ROBUST,
        "### Why Levant's differentiator needs the φ floor",
    ));
    let figure = |est: QdEstimator| {
        let lc = LoopConfig {
            encoder_counts: Some(EncoderCounts::Same(1 << 17)),
            qd_estimator: est,
            ..Default::default()
        };
        let f = lc.sensor_figures(3, H).unwrap();
        (f.sigma_q[0], f.sigma_qd[0])
    };
    let (sq, levant) = figure(QdEstimator::Levant);
    let (_, difference) = figure(QdEstimator::Difference);
    check_after(&p, "gives σq̇ =", levant);
    check_after(&p, "differentiator against", difference);
    check_after(&p, "for the difference filter,", levant / difference);
    let t1 = PpItsmcParams::default();
    let r = r0(t1.delta_l, t1.delta_u);
    check_after(&p, "(σs ≈", sigma_s(t1.kp, r, t1.psi_inf[0], sq, levant));
    check_after(&p, "against δs =", t1.delta_s);
}

/// (I11) and (I12): the runs the derivation describes, at the parameters it
/// prints (the windup run's phi, bound and s0; the phi of the exact
/// convergence).
#[test]
fn implicit_the_described_runs() {
    use prescribed::control::implicit_sta::{implicit_step, ImplicitSta};
    use prescribed::control::AdaptiveSuperTwisting;
    let p = prose(&section(IMPLICIT, "## Derivation"));
    let law = AdaptiveSuperTwisting::new(10.0, A20, 30.0, A40, 30.0, 0.01).unwrap();
    // (I11): "In the test (φ = 5, ū = 20, s0 = 5), that winds z up to more than
    // five times ū and overshoots s = 0 by more than 0.5. The conditioned step
    // keeps |z| ≤ ū."
    let phi = parse(&after(&p, "In the test (φ =")).0;
    let limit = parse(&after(
        &p,
        &format!("In the test (φ = {}, ū =", after(&p, "In the test (φ =")),
    ))
    .0;
    let s0 = parse(&after(&p, ", s0 =")).0;
    assert!(
        p.contains("that winds z up to more than five times ū and overshoots s = 0 by more than")
    );
    let overshoot = parse(&after(&p, "overshoots s = 0 by more than")).0;
    assert!(p.contains("The conditioned step keeps |z| ≤ ū."));
    let g = law.gains(phi);
    let (mut s, mut z, mut z_max, mut low) = (s0, 0.0f64, 0.0f64, 0.0f64);
    for _ in 0..5_000 {
        let st = implicit_step(s, z, H, &g);
        s -= H * st.u.clamp(-limit, limit);
        z = st.z_next;
        z_max = z_max.max(z.abs());
        low = low.min(s);
    }
    assert!(
        z_max > 5.0 * limit && low < -overshoot,
        "naive: z_max {z_max}, min s {low}"
    );
    let (mut sta, mut s, mut z_max) = (ImplicitSta::new(0.0), s0, 0.0f64);
    for _ in 0..5_000 {
        let st = sta.step(s, H, &g, Some(limit)).unwrap();
        s -= H * st.u;
        z_max = z_max.max(sta.z.abs());
    }
    assert!(z_max <= limit, "conditioned: z_max {z_max}");
    // (I12): from s = 1 on the map's own value, exactly (0, 0) and staying there.
    let key =
        "The tests run the nominal loop from s = 1, iterated with the map's own value s_{k+1} = y \
               (what s_k − h u_k is in exact arithmetic), and find this for φ =";
    let phis = numbers_after(&p, key, 4);
    assert!(p.contains(&format!(
        "{key} {}, {}, {} and {}.",
        phis[0], phis[1], phis[2], phis[3]
    )));
    for printed in &phis {
        let g = law.gains(parse(printed).0);
        let (mut s, mut z, mut zero_at) = (1.0, 0.0, None);
        for k in 0..20_000 {
            let st = implicit_step(s, z, H, &g);
            (s, z) = (st.s_next, st.z_next);
            match (s == 0.0 && z == 0.0, zero_at) {
                (true, None) => zero_at = Some(k),
                (false, Some(_)) => panic!("phi {printed}: left (0, 0) at step {k}"),
                _ => {}
            }
        }
        assert!(zero_at.is_some(), "phi {printed}: never exactly (0, 0)");
    }
}

/// The sampled-data limit against the recursion it stands for, iterated as
/// the section says (steps, factors of x*, delays read from it), and the
/// fixes' delay bounds ("at most 4") against the crate's constants.
#[test]
fn robust_the_recursion_and_the_bounds() {
    let p = prose(&section(ROBUST, "### The sampled-data limit"));
    // "iterated 20 000 steps": the digits up to "steps", thin spaces and all.
    let key = "and the limit against the recursion itself iterated";
    let rest = &p[p.find(key).unwrap_or_else(|| panic!("{key:?}")) + key.len()..];
    let digits: String = rest
        .chars()
        .take_while(|c| c.is_ascii_digit() || c.is_whitespace())
        .filter(|c| c.is_ascii_digit())
        .collect();
    let steps: usize = digits.parse().unwrap();
    assert!(rest
        .trim_start()
        .trim_start_matches(|c: char| c.is_ascii_digit() || c.is_whitespace())
        .starts_with("steps"));
    let below = parse(&after(&p, "steps (decays at")).0;
    let above = parse(&after(&p, "x*, grows at")).0;
    let dmax: usize = after(&p, "x*, d = 0..").parse().unwrap();
    let simulate = |x: f64, d: usize| {
        let mut s = vec![1.0; d + 1];
        let mut z = 0.0;
        for _ in 0..steps {
            let seen = s[d];
            let next = s[0] - A20 * x * seen - z;
            z += A40 * x * x * seen;
            s.rotate_right(1);
            s[0] = next;
        }
        s.iter().fold(z.abs(), |m, v| m.max(v.abs()))
    };
    for d in 0..=dmax {
        let xs = critical_x(A20, A40, d);
        assert!(simulate(below * xs, d) < 1e-3, "d {d}: does not decay");
        assert!(simulate(above * xs, d) > 1e3, "d {d}: does not grow");
    }
    let fixes = prose(&section(
        ROBUST,
        "## 3. The fixes (`src/control/pp_itsmc_robust.rs`)",
    ));
    use prescribed::control::{delay_predictor, saturation_compensator};
    check_after(
        &fixes,
        "(`compensator_delay` d [0], at most",
        saturation_compensator::MAX_DELAY as f64,
    );
    check_after(
        &fixes,
        "`delay_prediction` d [0], at most",
        delay_predictor::MAX_DELAY as f64,
    );
}

/// docs/implicit_sta.md (I17): the floors and radii of the table, from the
/// controller's own floor (`PpItsmcRobust::phi_low`) and the loop it runs.
#[test]
fn implicit_the_floor_of_both_laws() {
    use prescribed::control::{PpItsmcRobust, PpItsmcRobustParams, ReachingDiscretisation};
    use std::sync::Arc;
    let sec = section(IMPLICIT, "## The floor of both laws (I17)");
    let t = table(&sec, "| loop at b_min = 0.28, told 2 ms, N = 3 |");
    assert_eq!(t[0][1..], ["estimate off", "estimate at 50/s"]);
    let arm = Arc::new(prescribed::model::SerialChain::default_arm());
    let floor = |p: PpItsmcRobustParams| PpItsmcRobust::new(arm.clone(), p).unwrap().phi_low()[0];
    let design = |wb: f64, both: bool| PpItsmcRobustParams {
        reaching_discretisation: ReachingDiscretisation::Implicit,
        phi_cap: 0.0,
        implicit_horizon: 3.0,
        estimate_bandwidth: wb,
        floor_both_laws: both,
        plant_gain_min: 0.28,
        delay_prediction: 2,
        ..Default::default()
    };
    let sl = surface(0.28, 2, true);
    let radius = |wb: f64, phi: f64| {
        let m = if wb > 0.0 {
            implicit_surface_loop_matrix_estimate(&sl, phi, 3.0, 2, 1.0 - (-wb * H).exp())
        } else {
            implicit_surface_loop_matrix_horizon(&sl, phi, 3.0, 2)
        };
        matrix_spectral_radius(&m)
    };
    let explicit = floor(PpItsmcRobustParams {
        plant_gain_min: 0.28,
        delay_prediction: 2,
        ..Default::default()
    });
    for (col, wb) in [(1, 0.0), (2, 50.0)] {
        let free = floor(design(wb, false));
        let edge = first_stable_from(free, |phi| radius(wb, phi));
        let values = [
            free,
            radius(wb, free),
            edge,
            explicit,
            floor(design(wb, true)),
        ];
        for (row, x) in t[1..].iter().zip(values) {
            rounds(&row[col], x, &format!("(I17) {} wb {wb}", row[0]));
        }
    }
}

/// The lower edge of the first stable stretch above `lo` (radius < 1), on
/// a fine geometric grid refined by bisection.
fn first_stable_from(lo: f64, radius: impl Fn(f64) -> f64) -> f64 {
    let (mut a, mut b) = (lo, lo);
    while radius(b) >= 1.0 {
        a = b;
        b *= 1.001;
        assert!(b < 1e3 * lo, "no stable phi above {lo}");
    }
    while (b - a) > 1e-10 * b {
        let m = 0.5 * (a + b);
        if radius(m) >= 1.0 {
            a = m;
        } else {
            b = m;
        }
    }
    b
}
