// Timestamps of the API (UTC, possibly without an offset) and durations for the job list.

export function parseTime(text) {
  if (!text) return null;
  const hasZone = /[zZ]|[+-]\d\d:?\d\d$/.test(text);
  return new Date(hasZone ? text : `${text}Z`);
}

export function formatDuration(seconds) {
  if (seconds === null || !Number.isFinite(seconds)) return "—";
  const s = Math.max(0, Math.round(seconds));
  if (s < 60) return `${s} s`;
  const m = Math.floor(s / 60);
  if (m < 60) return `${m} min ${String(s % 60).padStart(2, "0")} s`;
  return `${Math.floor(m / 60)} h ${String(m % 60).padStart(2, "0")} min`;
}

/** Elapsed and estimated remaining seconds of a job status. */
export function jobTimes(job, now = new Date()) {
  const created = parseTime(job.created_at);
  const started = parseTime(job.started_at);
  const finished = parseTime(job.finished_at);
  const from = started ?? created;
  const elapsed = from ? ((finished ?? now) - from) / 1000 : null;
  let remaining = null;
  if (job.status === "running" && elapsed !== null && job.progress > 0.01) remaining = (elapsed * (1 - job.progress)) / job.progress;
  if (["succeeded", "failed", "cancelled"].includes(job.status)) remaining = 0;
  return { elapsed, remaining };
}
