// View of ``mesh-surrogate`` (Section 7.2.1): fit and validation errors per fitted quantity, and
// the surrogate evaluated from its Legendre × Fourier coefficients.

import { COLORS, axis, linspace, missing, need, scalarTable } from "../plot_helpers.js";
import { labelOf } from "../units.js";

/** Legendre polynomials P_0 … P_degree at x (the three-term recurrence numpy's legvander uses). */
function legendre(x, degree) {
  const p = [1];
  if (degree >= 1) p.push(x);
  for (let n = 1; n < degree; n += 1) p.push(((2 * n + 1) * x * p[n] - n * p[n - 1]) / (n + 1));
  return p;
}

/** x mapped to [−1, 1] over [lo, hi] and clipped; 0 for a degenerate range. */
function scaled(value, [lo, hi]) {
  return hi > lo ? Math.min(1, Math.max(-1, (2 * (value - lo)) / (hi - lo) - 1)) : 0;
}

/** F_0 = 1, F_{2h−1} = cos 2πhτ, F_{2h} = sin 2πhτ (τ in mesh periods). */
function fourier(phase, harmonics) {
  const f = [1];
  for (let h = 1; h <= harmonics; h += 1) f.push(Math.cos(2 * Math.PI * h * phase), Math.sin(2 * Math.PI * h * phase));
  return f;
}

/** Σ c[a][d][f] P_a(x_δ) P_d(x_γ) F_f(τ) of one quantity (its SI unit) at δ̄ [µm], γ [deg], τ. */
export function evaluateSurrogate(basis, coefficients, deflectionUm, twistDeg, phase) {
  const pd = legendre(scaled(deflectionUm, basis.deflection_range_um), basis.deflection_degree);
  const pg = legendre(scaled(twistDeg, basis.twist_range_deg), basis.twist_degree);
  const f = fourier(phase, basis.harmonics);
  let sum = 0;
  coefficients.forEach((byTwist, a) => byTwist.forEach((byPhase, d) => byPhase.forEach((c, k) => { sum += c * pd[a] * pg[d] * f[k]; })));
  return sum;
}

/** Mean over one mesh period, from 4H + 4 equally spaced phases (exact for H harmonics). */
export function meshAveraged(basis, coefficients, deflectionUm, twistDeg) {
  const count = 4 * basis.harmonics + 4;
  let sum = 0;
  for (let i = 0; i < count; i += 1) sum += evaluateSurrogate(basis, coefficients, deflectionUm, twistDeg, i / count);
  return sum / count;
}

const NAMES = {
  k_m_N_per_m: ["k_m", "k_m [N/m]"],
  k_t_Nm_per_rad: ["k_t", "k_t [N·m/rad]"],
  b_bar_m: ["b̄", "b̄ [m]"],
  c_bar_m: ["c̄", "c̄ [m]"],
  mean_separation_m: ["h̄", "h̄, mean separation [m]"],
  modification_moment_Nm: ["M_h", "M_h, modification moment [N·m]"],
};
const nameOf = (name, short = false) => NAMES[name]?.[short ? 0 : 1] ?? labelOf(name);
const ERROR_TICKS = [1e-5, 1e-4, 1e-3, 2e-3, 5e-3, 1e-2, 2e-2, 5e-2, 0.1, 0.2, 0.5, 1, 2, 5];

const SHOWN = {
  k_m_N_per_m: { label: "mesh stiffness k_m [N/µm]", scale: 1e-6 },
  k_t_Nm_per_rad: { label: "twist stiffness k_t [N·m/rad]", scale: 1 },
};

const ERRORS = [
  ["fit_rms_relative_error", "fit, RMS", COLORS.series[0], ""],
  ["fit_max_relative_error", "fit, max", COLORS.series[0], "/"],
  ["validation_rms_relative_error", "validation, RMS", COLORS.series[1], ""],
  ["validation_max_relative_error", "validation, max", COLORS.series[1], "/"],
];

function errorPanel(quantities) {
  return {
    type: "plot",
    id: "errors",
    title: "Fit errors (on the sampling grid) and validation errors (random off-grid states vs the contact model), relative to each quantity's RMS",
    data: ERRORS.map(([key, name, color, shape]) => ({
      type: "bar", name, x: quantities.map((q) => nameOf(q.name, true)), y: quantities.map((q) => q[key]),
      marker: { color, pattern: { shape } },
    })),
    layout: { barmode: "group", xaxis: axis("fitted quantity"), yaxis: axis("relative error [%]", { type: "log", tickvals: ERROR_TICKS, tickformat: ".1~%" }) },
  };
}

function versusTwist(basis, quantity, shown) {
  const [lo, hi] = basis.deflection_range_um;
  const twists = linspace(basis.twist_range_deg[0], basis.twist_range_deg[1], 41);
  const deflections = [["lowest", lo], ["mid", (lo + hi) / 2], ["highest", hi]];
  return {
    type: "plot",
    id: `surrogate-${quantity.name}`,
    title: `Surrogate ${shown.label.split(" [")[0]}, mesh averaged, vs relative twist (evaluated from the coefficients; the result carries no samples — the fit errors above measure the distance to them)`,
    data: deflections.map(([where, deflection], i) => ({
      type: "scatter", mode: "lines", name: `δ̄ = ${deflection.toPrecision(3)} µm (${where} fitted)`,
      x: twists, y: twists.map((g) => shown.scale * meshAveraged(basis, quantity.coefficients, deflection, g)),
      line: { color: COLORS.series[i], width: where === "mid" ? 3 : 1.5, dash: where === "mid" ? "solid" : "dot" },
    })),
    layout: { xaxis: axis("relative twist γ = θp − θg [deg]"), yaxis: axis(shown.label) },
  };
}

function overCycle(basis, quantity, shown) {
  const deflection = (basis.deflection_range_um[0] + basis.deflection_range_um[1]) / 2;
  const twist = (basis.twist_range_deg[0] + basis.twist_range_deg[1]) / 2;
  const phases = linspace(0, 1, 65);
  return {
    type: "plot",
    id: `cycle-${quantity.name}`,
    title: `Surrogate ${shown.label.split(" [")[0]} over the mesh cycle at mid deflection ${deflection.toPrecision(3)} µm and twist ${twist.toPrecision(3)}°`,
    data: [{
      type: "scatter", mode: "lines", name: "surrogate", x: phases,
      y: phases.map((t) => shown.scale * evaluateSurrogate(basis, quantity.coefficients, deflection, twist, t)),
      line: { color: COLORS.nonlinear },
    }],
    layout: { xaxis: axis("mesh phase τ [mesh periods]"), yaxis: axis(shown.label) },
  };
}

export function panels(result) {
  const absent = need(result, ["basis", "quantities"]);
  if (absent) return [missing("errors", "Surrogate errors", absent)];
  const { basis, quantities } = result;
  const out = [
    errorPanel(quantities),
    {
      type: "table", id: "quantities", title: `Fitted quantities (${result.samples ?? "?"} exact contact states; degree ${basis.deflection_degree} in δ̄, ${basis.twist_degree} in γ, ${basis.harmonics} mesh harmonics)`,
      columns: [{ key: "name", label: "Quantity" }, { key: "rms_value", label: "RMS value (SI)" }, ...ERRORS.map(([key, label]) => ({ key, label: `${label} error` }))],
      rows: quantities.map((q) => ({ ...q, name: nameOf(q.name) })),
    },
    scalarTable("validation", "Fast mesh vs the full contact model (random off-grid states)", result.validation),
  ];
  for (const [name, shown] of Object.entries(SHOWN)) {
    const quantity = quantities.find((q) => q.name === name);
    if (!quantity) {
      out.push(missing(`surrogate-${name}`, nameOf(name), `the result has no fitted “${name}”`));
      continue;
    }
    out.push(versusTwist(basis, quantity, shown), overCycle(basis, quantity, shown));
  }
  return out;
}
