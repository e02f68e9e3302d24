// Units encoded in gearvib field names (`face_width_mm`, `k_N_per_m`) and readable labels.

const SUFFIXES = [
  ["_N_per_mm_per_um", "N/(mm·µm)"],
  ["_Nm_per_rad", "N·m/rad"],
  ["_N_per_um", "N/µm"],
  ["_N_per_m", "N/m"],
  ["_kg_m2", "kg·m²"],
  ["_Nm", "N·m"],
  ["_GPa", "GPa"],
  ["_deg", "deg"],
  ["_rad", "rad"],
  ["_rpm", "rpm"],
  ["_mm", "mm"],
  ["_um", "µm"],
  ["_Hz", "Hz"],
  ["_kg", "kg"],
  ["_N", "N"],
  ["_s", "s"],
  ["_m", "m"],
];

export function splitUnit(key) {
  for (const [suffix, unit] of SUFFIXES) {
    if (key.endsWith(suffix) && key.length > suffix.length) return { base: key.slice(0, -suffix.length), unit };
  }
  return { base: key, unit: "" };
}

export function humanize(text) {
  const words = text.replace(/_/g, " ").trim();
  return words.charAt(0).toUpperCase() + words.slice(1);
}

/** "face_width_mm" -> "Face width [mm]" */
export function labelOf(key) {
  const { base, unit } = splitUnit(key);
  return unit ? `${humanize(base)} [${unit}]` : humanize(base);
}

export function formatNumber(value) {
  if (typeof value !== "number") return String(value);
  if (Number.isInteger(value)) return String(value);
  const magnitude = Math.abs(value);
  if (magnitude !== 0 && (magnitude < 1e-3 || magnitude >= 1e6)) return value.toExponential(4);
  return value.toPrecision(6).replace(/\.?0+$/, "");
}
