// View of ``phasing``: harmonic table with categories and cancelled loads, planet phase
// diagram, net force/moment harmonic bars from the numerical verification.

import { COLORS, axis, missing, need } from "../plot_helpers.js";
import { designPlanetAngles, planetLayoutPanel } from "./planet_layout.js";

const GROUPS = ["radial_force", "tilting_moment", "axial_thrust", "torque"];

function cancelled(vanishing, member) {
  const v = vanishing?.[member];
  if (!v) return "—";
  const gone = GROUPS.filter((g) => v[g]).map((g) => g.replace("_", " "));
  return gone.length ? gone.join(", ") : "none";
}

export function panels(result, spec) {
  const absent = need(result, ["harmonics"]);
  if (absent) return [missing("harmonics", "Harmonics", absent)];
  const out = [{
    type: "table",
    id: "harmonics",
    title: `Mesh harmonics (${result.spacing_pattern ?? ""} spacing): categories and cancelled net loads`,
    columns: [
      { key: "harmonic", label: "p" }, { key: "k", label: "k" }, { key: "category", label: "sun-planet" }, { key: "ring_category", label: "ring-planet" },
      { key: "sun", label: "cancelled on sun" }, { key: "ring", label: "cancelled on ring" }, { key: "carrier", label: "cancelled on carrier" },
      { key: "modes", label: "excites modes" }, { key: "equations", label: "equations" },
    ],
    rows: result.harmonics.map((h) => ({ ...h, sun: cancelled(h.vanishing, "sun"), ring: cancelled(h.vanishing, "ring"), carrier: cancelled(h.vanishing, "carrier"), modes: (h.mode_types ?? []).join(", ") })),
  }];
  const design = spec?.design;
  if (Array.isArray(result.planets) && design?.sun?.base_radius_mm) {
    const phi = ((design.sun_planet_mesh?.operating_pressure_angle_deg ?? 20) * Math.PI) / 180;
    const sun = design.sun.base_radius_mm / Math.cos(phi);
    const planet = design.planet.base_radius_mm / Math.cos(phi);
    out.push(planetLayoutPanel("planet-layout", "Planet phase diagram (sp: sun-planet, rp: ring-planet phase, mesh cycles)", result.planets, { sun, planet, ring: sun + 2 * planet, carrier: sun + planet }));
  } else if (design?.planet_count) {
    out.push(planetLayoutPanel("planet-layout", "Planet positions", designPlanetAngles(design).map((angle, i) => ({ planet: i + 1, angle_deg: angle })), { sun: 1, planet: 0.6, ring: 2.2, carrier: 1.6 }));
  } else out.push(missing("planet-layout", "Planet phase diagram", "the result has no “planets”"));
  const verification = result.verification;
  if (!verification?.harmonics?.length) {
    out.push(missing("verification", "Numerical verification", "no numerical verification in this result (option verify off)"));
    return out;
  }
  const p = verification.harmonics.map((h) => h.harmonic);
  for (const member of ["sun", "ring", "carrier"]) {
    out.push({
      type: "plot",
      id: `net-${member}`,
      title: `Net load harmonics on the ${member}, relative to full addition (numerical verification${verification.agrees ? ", agrees with the rules" : ", DISAGREES with the rules"})`,
      data: GROUPS.map((group, i) => ({
        type: "bar",
        name: group.replace("_", " "),
        x: p,
        y: verification.harmonics.map((h) => Math.max(h.members?.[member]?.[`relative_${group}`] ?? 0, 1e-18)),
        marker: { color: COLORS.series[i] },
      })),
      layout: { barmode: "group", xaxis: axis("mesh harmonic p [–]", { dtick: 1 }), yaxis: axis("net load / full addition [–]", { type: "log", range: [-18, 0.3] }) },
    });
  }
  if (verification.harmonics.length && result.warnings?.length) out.push(missing("warnings", "Warnings", result.warnings.join("; ")));
  return out;
}
