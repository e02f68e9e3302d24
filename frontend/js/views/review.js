// View of ``review``: the check table with pass/fail, measured against limit bars (each relative to
// its own limit, units differ between checks) and, with a baseline, the comparison: baseline and
// design side by side and the table of changes with the regressions.

import { axis, missing, need } from "../plot_helpers.js";

const PASS = "#2ca02c";
const FAIL = "#d62728";
const BASELINE = "#7f7f7f";

function relative(entry) {
  return entry.measured === null || entry.measured === undefined || !entry.limit ? null : entry.measured / entry.limit;
}

function limitText(entry) {
  return `${entry.comparison === "<=" ? "≤" : "≥"} ${entry.limit} ${entry.unit}`;
}

function checkTable(result) {
  return {
    type: "table",
    id: "checks",
    title: `Checks: ${result.verdict === "pass" ? "PASS" : "FAIL"} (${result.passed} passed, ${result.failed} failed)`,
    columns: [
      { key: "name", label: "check" }, { key: "verdict", label: "verdict" }, { key: "measured", label: "measured" },
      { key: "limit", label: "limit" }, { key: "analysis", label: "from analysis" }, { key: "job", label: "job" },
      { key: "reused", label: "reused" }, { key: "explanation", label: "explanation" },
    ],
    rows: result.checks.map((entry) => ({
      name: entry.name,
      verdict: entry.passed ? "pass" : "FAIL",
      measured: entry.measured === null ? null : `${Number(entry.measured.toPrecision(4))} ${entry.unit}`,
      limit: limitText(entry),
      analysis: entry.analysis,
      job: entry.job_id ? entry.job_id.slice(0, 8) : "not stored",
      reused: entry.reused ? "yes" : "no",
      explanation: entry.explanation,
    })),
  };
}

function measuredBars(result) {
  const names = result.checks.map((entry) => entry.name);
  const hover = result.checks.map((entry) => `${entry.name}<br>measured ${entry.measured ?? "n/a"} ${entry.unit}<br>limit ${limitText(entry)}`);
  return {
    type: "plot",
    id: "measured-vs-limit",
    title: "Measured value against its limit (each relative to its own limit; ≤ checks pass below 1, ≥ checks above)",
    data: [
      { type: "bar", name: "limit", x: names, y: names.map(() => 1), marker: { color: "rgba(0,0,0,0.15)" }, hoverinfo: "skip" },
      {
        type: "bar", name: "measured", x: names, y: result.checks.map(relative), hovertext: hover, hoverinfo: "text",
        marker: { color: result.checks.map((entry) => (entry.passed ? PASS : FAIL)) },
      },
    ],
    layout: { barmode: "group", xaxis: axis("check"), yaxis: axis("measured / limit [–]", { rangemode: "tozero" }) },
  };
}

function comparisonBars(result) {
  const before = new Map(result.baseline.checks.map((entry) => [entry.name, entry]));
  const shared = result.checks.filter((entry) => before.has(entry.name));
  const names = shared.map((entry) => entry.name);
  return {
    type: "plot",
    id: "comparison",
    title: `Baseline (${result.baseline.source === "job" ? `job ${result.baseline.job_id.slice(0, 8)}` : "design"}, ${result.baseline.verdict}) against this design, each relative to its limit`,
    data: [
      { type: "bar", name: "baseline", x: names, y: shared.map((entry) => relative(before.get(entry.name))), marker: { color: BASELINE } },
      { type: "bar", name: "design", x: names, y: shared.map(relative), marker: { color: shared.map((entry) => (entry.passed ? PASS : FAIL)) } },
    ],
    layout: { barmode: "group", xaxis: axis("check"), yaxis: axis("measured / limit [–]", { rangemode: "tozero" }) },
  };
}

function changeTable(comparison) {
  const regressions = comparison.regressions.length;
  return {
    type: "table",
    id: "changes",
    title: regressions ? `Changes from the baseline: ${regressions} regressions` : "Changes from the baseline: no regressions",
    columns: [
      { key: "check", label: "check" }, { key: "kind", label: "change" }, { key: "regression", label: "regression" },
      { key: "baseline", label: "baseline" }, { key: "design", label: "design" }, { key: "change_percent", label: "change [%]" },
      { key: "message", label: "what changed" },
    ],
    rows: comparison.changes.map((change) => ({ ...change, regression: change.regression ? "REGRESSION" : "no" })),
  };
}

export function panels(result) {
  const absent = need(result, ["checks", "verdict"]);
  if (absent) return [missing("checks", "Checks", absent)];
  const out = [checkTable(result), measuredBars(result)];
  if (!result.comparison || !result.baseline) return out;
  return [...out, comparisonBars(result), changeTable(result.comparison)];
}
