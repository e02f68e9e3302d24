// Transverse drawing of a planetary set: sun, ring, carrier circle and planets at their angles,
// each planet labelled with its sun-planet and ring-planet mesh phases (mesh cycles).

import { COLORS, axis, circle } from "../plot_helpers.js";

/**
 * @param planets [{planet, angle_deg, sun_planet_phase_cycles?, ring_planet_phase_cycles?}]
 * @param radii {sun, planet, ring, carrier} in mm
 */
export function planetLayoutPanel(id, title, planets, radii) {
  const data = [];
  const ring = (radius, name, color, dash) => ({ ...circle(0, 0, radius), type: "scatter", mode: "lines", name, line: { color, dash, width: 1.5 }, hoverinfo: "name" });
  data.push(ring(radii.ring, "ring pitch circle", "#7f7f7f"));
  data.push(ring(radii.sun, "sun pitch circle", COLORS.pinion));
  data.push(ring(radii.carrier, "carrier circle", "#bbbbbb", "dot"));
  const px = [];
  const py = [];
  planets.forEach((planet, index) => {
    const angle = (planet.angle_deg * Math.PI) / 180;
    const cx = radii.carrier * Math.cos(angle);
    const cy = radii.carrier * Math.sin(angle);
    const outline = circle(cx, cy, radii.planet, 91);
    data.push({ ...outline, type: "scatter", mode: "lines", name: `planet ${planet.planet}`, showlegend: index === 0, legendgroup: "planets", line: { color: COLORS.gear, width: 1.5 }, hoverinfo: "skip" });
    px.push(cx);
    py.push(cy);
  });
  const phase = (value) => (typeof value === "number" ? value.toFixed(3) : "—");
  data.push({
    type: "scatter",
    mode: "markers+text",
    x: px,
    y: py,
    name: "planet centres",
    marker: { color: COLORS.gear, size: 7 },
    text: planets.map((p) => `P${p.planet} ${p.angle_deg.toFixed(1)}°<br>sp ${phase(p.sun_planet_phase_cycles)}, rp ${phase(p.ring_planet_phase_cycles)}`),
    textposition: "middle center",
    textfont: { size: 10 },
    hovertext: planets.map((p) => `planet ${p.planet}: ψ = ${p.angle_deg.toFixed(3)}°, sun-planet phase ${phase(p.sun_planet_phase_cycles)} cycles, ring-planet phase ${phase(p.ring_planet_phase_cycles)} cycles`),
    hoverinfo: "text",
  });
  return {
    type: "plot",
    id,
    title,
    tall: true,
    data,
    layout: {
      xaxis: axis("x [mm]"),
      yaxis: axis("y [mm]", { scaleanchor: "x", scaleratio: 1 }),
      showlegend: true,
    },
  };
}

/** Planet angles of a planetary design document (deg), as the schema defines the spacing. */
export function designPlanetAngles(design) {
  const count = design?.planet_count ?? 0;
  if (design?.planet_spacing === "custom" || Array.isArray(design?.planet_angles_deg)) return design.planet_angles_deg ?? [];
  if (design?.planet_spacing === "diametrically-opposed") {
    return Array.from({ length: count }, (_, i) => ((i % 2) * 180 + Math.floor(i / 2) * (360 / count)));
  }
  return Array.from({ length: count }, (_, i) => (360 * i) / count);
}
