// View of ``pair-modes``: frequency table, modal strain energy bars (Fig. 3.5 style), animated
// 3-D mode shapes of pinion and gear.

import { COLORS, axis, missing, need } from "../plot_helpers.js";
import { modeShapePanel } from "./mode_shapes3d.js";

function bearingShare(mode) {
  return (mode.bearing_energy ?? []).reduce((sum, b) => sum + Math.abs(b.x) + Math.abs(b.y) + Math.abs(b.z) + Math.abs(b.tilt) + Math.abs(b.twist) + Math.abs(b.rotation), 0);
}

/**
 * Body centres in the mesh frame of Section 2.2.1 (Fig. 2.1, Eqs. 2.1–2.2), mm: the pinion centre
 * at the origin, E1 along the line of action, which touches the pinion base circle at (0, r_p)
 * (contact positions b are measured along E1 from there, Eq. 2.2) and the gear base circle at
 * (B, r_p), B = (r_p + r_g) tan Φ; the gear centre lies r_g beyond the line, at (B, r_p + r_g),
 * a distance (r_p + r_g)/cos Φ = the centre distance from the pinion. This is the side for which
 * the x, z, φ and β coefficients of the mesh deflection row w (Eq. 2.1;
 * gearvib/solver/mesh/equivalent_stiffness.py) are the rigid-body kinematics of the two contact points:
 * +β_p and +β_g both compress the mesh, so R = −r_p/r_g (pair_inertia.speed_ratio).
 */
export function meshFrame(bodies) {
  const rp = bodies.base_radius_pinion_mm;
  const rg = bodies.base_radius_gear_mm;
  const big = (rp + rg) * Math.tan((bodies.operating_pressure_angle_deg * Math.PI) / 180);
  return { pinion: [0, 0, 0], gear: [big, rp + rg, 0], lineOfAction: { x: [0, big], y: [rp, rp] } };
}

/** Mode-shape entries by q order (φ, θ, β, x, y, z per body; rad and m) → motions in rad and mm. */
function motionsOf(names, shape) {
  const motions = {};
  names.forEach((name, i) => {
    const [dof, side] = name.split("_");
    const body = side === "p" ? "pinion" : "gear";
    motions[body] ??= { x: 0, y: 0, z: 0, phi: 0, theta: 0, beta: 0 };
    const value = shape[i];
    if (["x", "y", "z"].includes(dof)) motions[body][dof] = value * 1e3;
    else motions[body][dof] = value;
  });
  return motions;
}

export function panels(result) {
  const absent = need(result, ["modes"]);
  if (absent) return [missing("modes", "Modes", absent)];
  const modes = result.modes;
  const out = [{
    type: "table",
    id: "frequencies",
    title: "Natural frequencies",
    columns: [
      { key: "index", label: "Mode" }, { key: "frequency_Hz", label: "Frequency [Hz]" }, { key: "role", label: "Role" },
      { key: "k_m_energy_share", label: "k_m energy share" }, { key: "k_t_energy_share", label: "k_t energy share" },
    ],
    rows: modes,
  }];
  const labels = modes.map((m) => `${m.index}: ${m.frequency_Hz.toFixed(0)} Hz`);
  out.push({
    type: "plot",
    id: "energy",
    title: "Modal strain energy shares (Fig. 3.5 style)",
    data: [
      { type: "bar", name: "mesh k_m", x: labels, y: modes.map((m) => m.k_m_energy_share), marker: { color: COLORS.nonlinear } },
      { type: "bar", name: "twist k_t", x: labels, y: modes.map((m) => m.k_t_energy_share), marker: { color: COLORS.down } },
      { type: "bar", name: "bearings", x: labels, y: modes.map(bearingShare), marker: { color: "#999" } },
    ],
    layout: { barmode: "stack", xaxis: axis("mode (frequency)"), yaxis: axis("strain energy share [–]", { range: [0, 1.05] }) },
  });
  const bodies = result.bodies;
  if (!Array.isArray(result.dof_names) || !bodies || !modes.every((m) => Array.isArray(m.shape))) {
    out.push(missing("mode-shape", "Mode shapes", "the result has no “dof_names”, “bodies” or mode “shape” to animate"));
    return out;
  }
  const frame = meshFrame(bodies);
  const half = bodies.face_width_mm / 2;
  out.push(modeShapePanel(
    "mode-shape",
    "Mode shape (animated; mesh frame of Fig. 2.1: E1 along the line of action, E3 axial, pinion centre at the origin)",
    [
      { name: "pinion", center: frame.pinion, radius: bodies.base_radius_pinion_mm, halfWidth: half, color: COLORS.pinion },
      { name: "gear", center: frame.gear, radius: bodies.base_radius_gear_mm, halfWidth: half, color: COLORS.gear },
    ],
    modes.map((m) => ({ label: `mode ${m.index}: ${m.frequency_Hz.toFixed(1)} Hz${m.role ? ` (${m.role})` : ""}`, motions: motionsOf(result.dof_names, m.shape) })),
    [{ name: "line of action (E1)", x: frame.lineOfAction.x, y: frame.lineOfAction.y, z: [0, 0], color: "#444" }],
  ));
  return out;
}
