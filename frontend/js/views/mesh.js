// Views of ``mesh`` (mesh cycle, mean contact pattern heatmap, instantaneous pattern with a
// mesh-position slider stepping through contact_pattern.frames, contact lines drawn) and ``mesh-sweep``
// (stiffness nonlinearity versus torque, deflection or twist).

import { COLORS, axis, missing, need } from "../plot_helpers.js";
import { labelOf } from "../units.js";

function cyclePlot(cycle, id, title, fields, yTitle) {
  const present = fields.filter(([key]) => Array.isArray(cycle[key]));
  if (!present.length) return missing(id, title, `the result has no ${fields.map(([key]) => `“mesh_cycle.${key}”`).join(", ")}`);
  return {
    type: "plot",
    id,
    title,
    data: present.map(([key, name], i) => ({ type: "scatter", mode: "lines", name, x: cycle.position, y: cycle[key], line: { color: COLORS.series[i] } })),
    layout: { xaxis: axis("mesh position [mesh periods]"), yaxis: axis(yTitle) },
  };
}

function heatmap(id, title, x, y, grid, lines) {
  const data = [{ type: "heatmap", x, y, z: grid[0]?.length === y.length ? transpose(grid) : grid, colorscale: "YlOrRd", reversescale: true, colorbar: { title: { text: "N/mm" } }, name: "line load" }, ...lineTraces(lines)];
  return { type: "plot", id, title, compare: false, data, layout: { xaxis: axis("pinion roll angle [deg]"), yaxis: axis("face position [mm]") } };
}

/** [roll][face] grid → Plotly's z[face][roll]. */
function transpose(grid) {
  return grid[0].map((_, j) => grid.map((row) => row[j]));
}

function lineTraces(lines) {
  return (lines ?? []).map((line, i) => ({
    type: "scatter", mode: "lines", x: line.roll_angle_pinion_deg, y: line.face_position_mm ?? line.face_mm, name: "contact lines", showlegend: i === 0, legendgroup: "lines", line: { color: "#1f3b73", width: 2 },
  }));
}

/** The range of cell centres widened by half a cell, so frames share the heatmap's extent. */
function cellRange(centres) {
  const half = centres.length > 1 ? Math.abs(centres[1] - centres[0]) / 2 : 1;
  return [Math.min(...centres) - half, Math.max(...centres) + half];
}

/**
 * The instantaneous pattern with a mesh-position slider: per position the in-contact segment
 * centres coloured by line load (one colour scale for all frames) and the nominal contact lines.
 */
function framesPanel(id, pattern) {
  const frames = pattern.frames;
  const peak = Math.max(...frames.flatMap((f) => f.load_N_per_mm), 1e-12);
  const start = Math.max(0, frames.findIndex((f) => f.position === pattern.instantaneous_position));
  const traces = (frame) => [
    ...lineTraces(frame.contact_lines),
    {
      type: "scatter", mode: "markers", name: "segment line load", x: frame.roll_angle_pinion_deg, y: frame.face_position_mm,
      marker: { symbol: "square", size: 9, color: frame.load_N_per_mm, cmin: 0, cmax: peak, colorscale: "YlOrRd", reversescale: true, colorbar: { title: { text: "N/mm" } } },
      hovertemplate: "roll %{x:.2f}°<br>face %{y:.2f} mm<br>%{marker.color:.1f} N/mm<extra></extra>",
    },
  ];
  const layout = {
    xaxis: axis("pinion roll angle [deg]", { range: cellRange(pattern.roll_angle_pinion_deg) }),
    yaxis: axis("face position [mm]", { range: cellRange(pattern.face_position_mm ?? pattern.face_mm) }),
    plot_bgcolor: "#fbfbf8",
    uirevision: "pattern",
  };
  const controls = document.createElement("div");
  controls.className = "controls";
  const slider = document.createElement("input");
  slider.type = "range";
  slider.min = "0";
  slider.max = String(frames.length - 1);
  slider.step = "1";
  slider.value = String(start);
  slider.className = "position-slider";
  slider.setAttribute("aria-label", "mesh position");
  const label = document.createElement("span");
  label.className = "position-label";
  const describe = (index) => `position ${index + 1} of ${frames.length}: ${frames[index].position.toFixed(3)} mesh periods`;
  label.textContent = describe(start);
  const sliderLabel = document.createElement("label");
  sliderLabel.append("mesh position ", slider);
  controls.append(sliderLabel, label);
  return {
    type: "plot",
    id,
    title: "Contact pattern, instantaneous line load on the contact lines (mesh-position slider)",
    compare: false,
    controls,
    data: traces(frames[start]),
    layout,
    after(div) {
      div.dataset.frame = String(start);
      slider.addEventListener("input", async () => {
        const index = Number(slider.value);
        label.textContent = describe(index);
        await window.Plotly.react(div, traces(frames[index]), { ...div.layout });
        div.dataset.frame = String(index);
      });
    },
  };
}

export function contactPatternPanels(pattern, prefix = "") {
  if (!pattern) return [missing(`${prefix}pattern`, "Contact pattern", "the result has no contact pattern")];
  const x = pattern.roll_angle_pinion_deg;
  const y = pattern.face_position_mm ?? pattern.face_mm;
  const out = [];
  if (pattern.mean_load_N_per_mm) out.push(heatmap(`${prefix}pattern-mean`, "Contact pattern, mesh-cycle mean line load", x, y, pattern.mean_load_N_per_mm));
  if (Array.isArray(pattern.frames) && pattern.frames.length) {
    out.push(framesPanel(`${prefix}pattern-instantaneous`, pattern));
    return out;
  }
  const instantaneous = pattern.instantaneous_load_N_per_mm ?? pattern.load_N_per_mm;
  if (instantaneous) {
    const at = pattern.instantaneous_position !== undefined ? ` at mesh position ${pattern.instantaneous_position.toFixed(3)} (option pattern_position_index)` : "";
    out.push(heatmap(`${prefix}pattern-instantaneous`, `Contact pattern, instantaneous line load${at}`, x, y, instantaneous, pattern.contact_lines));
  }
  return out.length ? out : [missing(`${prefix}pattern`, "Contact pattern", "the contact pattern has no load grid")];
}

export function panels(result) {
  const cycle = result?.mesh_cycle;
  if (!cycle || !Array.isArray(cycle.position)) return [missing("mesh-cycle", "Mesh cycle", "the result has no “mesh_cycle.position”")];
  return [
    cyclePlot(cycle, "ste", "Static transmission error and mesh deflection", [["ste_um", "STE"], ["mesh_deflection_um", "mesh deflection δ̄"]], "transmission error [µm]"),
    cyclePlot(cycle, "k-m", "Translational mesh stiffness k_m (Eq. 2.19)", [["k_m_N_per_m", "k_m"]], "k_m [N/m]"),
    cyclePlot(cycle, "k-t", "Twist stiffnesses (Eqs. 2.22, 2.24, 2.26)", [["k_t_Nm_per_rad", "k_t"], ["k_pt_Nm_per_rad", "k_pt"], ["k_gt_Nm_per_rad", "k_gt"], ["k_ct_Nm_per_rad", "k_ct"]], "twist stiffness [N·m/rad]"),
    cyclePlot(cycle, "centre", "Centre of stiffness b̄, c̄ (Eq. 2.21)", [["b_bar_mm", "b̄ along the line of action"], ["c_bar_mm", "c̄ along the face"]], "centre of stiffness [mm]"),
    cyclePlot(cycle, "moments", "Twist moments (Eq. 2.6)", [["pinion_twist_moment_Nm", "pinion M_p·E2"], ["gear_twist_moment_Nm", "gear M_g·E2"], ["spread_twist_moment_Nm", "spread-twist k_t γ"]], "twist moment [N·m]"),
    ...contactPatternPanels(result.contact_pattern),
  ];
}

const SWEEP_FIELDS = [
  ["mean_k_m_N_per_m", "k_m [N/m]"],
  ["mean_k_t_Nm_per_rad", "k_t [N·m/rad]"],
  ["mean_k_ct_Nm_per_rad", "k_ct [N·m/rad]"],
  ["mean_c_bar_mm", "c̄ [mm]"],
  ["mean_mesh_deflection_um", "mesh deflection [µm]"],
  ["mean_contact_fraction", "contact fraction [–]"],
];

export function sweepPanels(result) {
  const absent = need(result, ["points"]);
  if (absent) return [missing("sweep", "Mesh sweep", absent)];
  const parameter = typeof result.parameter === "string" ? result.parameter : JSON.stringify(result.parameter);
  const x = result.points.map((p) => p.value);
  return SWEEP_FIELDS.filter(([key]) => result.points.every((p) => typeof p[key] === "number")).map(([key, title], i) => ({
    type: "plot",
    id: `sweep-${key}`,
    title: `Mesh-period mean ${title.split(" [")[0]} versus ${parameter}`,
    data: [{ type: "scatter", mode: "lines+markers", name: labelOf(key), x, y: result.points.map((p) => p[key]), line: { color: COLORS.series[i] } }],
    layout: { xaxis: axis(`${parameter} (sweep value)`), yaxis: axis(title) },
  }));
}
