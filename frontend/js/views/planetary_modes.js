// View of ``planetary-modes``: frequency table with type and multiplicity, energy bars, animated
// 3-D mode shapes of sun, ring, carrier and planets, and tracked frequencies of a sweep.

import { COLORS, axis, missing, need } from "../plot_helpers.js";
import { modeShapePanel } from "./mode_shapes3d.js";

const TYPE_COLORS = { "rotational-axial": "#1f77b4", "translational-tilting": "#d62728", planet: "#2ca02c", unclassified: "#7f7f7f", "rigid-body": "#000" };
const BODY_COLORS = { sun: "#1f77b4", ring: "#7f7f7f", carrier: "#ff7f0e" };

function motionOf(motion) {
  return { x: motion.x_m * 1e3, y: motion.y_m * 1e3, z: motion.z_m * 1e3, phi: motion.phi_rad, theta: motion.theta_rad, beta: motion.beta_rad };
}

export function panels(result) {
  const absent = need(result, ["modes"]);
  if (absent) return [missing("modes", "Modes", absent)];
  const modes = result.modes;
  const out = [{
    type: "table",
    id: "frequencies",
    title: `Natural frequencies (${result.method ?? ""}${result.stable === false ? ", UNSTABLE at this carrier speed" : ""})`,
    columns: [{ key: "index", label: "Mode" }, { key: "frequency_Hz", label: "Frequency [Hz]" }, { key: "type", label: "Type" }, { key: "multiplicity", label: "Multiplicity" }],
    rows: modes,
  }];
  const labels = modes.map((m) => `${m.index}: ${m.frequency_Hz.toFixed(0)} Hz`);
  if (modes.some((m) => m.kinetic_energy_fraction)) {
    const bodies = [...new Set(modes.flatMap((m) => Object.keys(m.kinetic_energy_fraction ?? {})))];
    out.push({
      type: "plot",
      id: "energy",
      title: "Kinetic energy share of each body per mode",
      data: bodies.map((body, i) => ({ type: "bar", name: body, x: labels, y: modes.map((m) => m.kinetic_energy_fraction?.[body] ?? 0), marker: { color: BODY_COLORS[body] ?? COLORS.series[(i + 2) % 10] } })),
      layout: { barmode: "stack", xaxis: axis("mode (frequency)"), yaxis: axis("kinetic energy share [–]", { range: [0, 1.05] }) },
    });
  } else out.push(missing("energy", "Energy shares", "the result has no energy fractions (option include_energy off)"));
  out.push({
    type: "plot",
    id: "frequency-types",
    title: "Frequencies by mode type",
    data: Object.keys(TYPE_COLORS).filter((type) => modes.some((m) => m.type === type)).map((type) => {
      const chosen = modes.filter((m) => m.type === type);
      return { type: "scatter", mode: "markers", name: type, x: chosen.map((m) => m.frequency_Hz), y: chosen.map((m) => m.multiplicity), marker: { color: TYPE_COLORS[type], size: 10 } };
    }),
    layout: { xaxis: axis("natural frequency [Hz]", { type: "log" }), yaxis: axis("multiplicity [–]", { dtick: 1, rangemode: "tozero" }) },
  });
  const geometry = result.geometry;
  const animated = modes.filter((m) => Array.isArray(m.motion));
  if (!geometry?.bodies || !animated.length) out.push(missing("mode-shape", "Mode shapes", "the result has no “geometry.bodies” or mode “motion” to animate"));
  else {
    const half = (geometry.face_width_mm ?? 20) / 2;
    const bodies = geometry.bodies.map((body) => ({
      name: body.body, center: body.center_mm, radius: body.base_radius_mm ?? 10, halfWidth: body.body === "carrier" ? half * 0.3 : half,
      color: BODY_COLORS[body.body] ?? COLORS.gear,
    }));
    out.push(modeShapePanel("mode-shape", "Mode shape (animated)", bodies, animated.map((m) => ({
      label: `mode ${m.index}: ${m.frequency_Hz.toFixed(1)} Hz, ${m.type}${m.multiplicity > 1 ? ` ×${m.multiplicity}` : ""}`,
      motions: Object.fromEntries(m.motion.map((motion) => [motion.body, motionOf(motion)])),
    }))));
  }
  if (result.sweep?.tracks) {
    out.push({
      type: "plot",
      id: "sweep",
      title: `Natural frequencies versus ${result.sweep.parameter}`,
      data: result.sweep.tracks.map((track) => ({ type: "scatter", mode: "lines+markers", name: `track ${track.track} (${track.type})`, x: result.sweep.values, y: track.frequencies_Hz, line: { color: TYPE_COLORS[track.type] ?? "#555" }, connectgaps: false })),
      layout: { xaxis: axis(result.sweep.parameter), yaxis: axis("natural frequency [Hz]"), showlegend: false },
    });
  }
  return out;
}
