// HTTP client of the gearvib REST API (/api/v1). Every failure becomes an ApiError carrying
// the service's {"detail": [{loc, msg, type}]} list, so callers can show errors at the field.

const BASE = "/api/v1";

export class ApiError extends Error {
  constructor(status, detail) {
    const items = Array.isArray(detail)
      ? detail
      : [{ loc: [], msg: typeof detail === "string" ? detail : JSON.stringify(detail ?? `HTTP ${status}`), type: `http_${status}` }];
    super(items.map((item) => (item.loc?.length ? `${item.loc.join(".")}: ${item.msg}` : item.msg)).join("; "));
    this.status = status;
    this.detail = items;
  }
}

// API keys: a service started with GEARVIB_API_KEYS answers 401 to data requests without one.
// The key is kept in localStorage and sent as a bearer token; on a 401 the dashboard asks for it
// (once: a request whose key another request just replaced retries with the new key; after the
// user cancels, it no longer asks until the page is reloaded).
const KEY_STORAGE = "gearvib.apiKey";
let keyDeclined = false;

function storedKey() {
  try {
    return localStorage.getItem(KEY_STORAGE) ?? "";
  } catch {
    return "";
  }
}

function askForKey(rejected) {
  if (keyDeclined) return "";
  const message = rejected
    ? "The API key was not accepted. Enter a gearvib API key:"
    : "This gearvib service needs an API key (gearvib keys new makes one):";
  const key = (window.prompt(message, "") ?? "").trim();
  if (!key) {
    keyDeclined = true;
    return "";
  }
  try {
    localStorage.setItem(KEY_STORAGE, key);
  } catch {
    // private mode: the key lasts until the page is closed
  }
  return key;
}

async function send(method, path, body, key) {
  const init = { method, headers: { accept: "application/json" } };
  if (key) init.headers.authorization = `Bearer ${key}`;
  if (body !== undefined) {
    init.headers["content-type"] = "application/json";
    init.body = JSON.stringify(body);
  }
  try {
    return await fetch(BASE + path, init);
  } catch (error) {
    throw new ApiError(0, `cannot reach the service (${error.message})`);
  }
}

async function request(method, path, body) {
  const sent = storedKey();
  let response = await send(method, path, body, sent);
  if (response.status === 401) {
    const current = storedKey();
    const key = current && current !== sent ? current : askForKey(Boolean(sent));
    if (key && key !== sent) response = await send(method, path, body, key);
  }
  if (response.status === 204) return null;
  const text = await response.text();
  let data = text;
  try {
    data = text ? JSON.parse(text) : null;
  } catch {
    // a non-JSON body is reported as text
  }
  if (!response.ok) throw new ApiError(response.status, data && data.detail !== undefined ? data.detail : data);
  return data;
}

export const api = {
  health: () => request("GET", "/health"),
  analyses: () => request("GET", "/analyses"),
  examples: () => request("GET", "/examples"),
  designs: () => request("GET", "/designs"),
  design: (id) => request("GET", `/designs/${encodeURIComponent(id)}`),
  createDesign: (design) => request("POST", "/designs", design),
  replaceDesign: (id, design) => request("PUT", `/designs/${encodeURIComponent(id)}`, design),
  deleteDesign: (id) => request("DELETE", `/designs/${encodeURIComponent(id)}`),
  jobs: () => request("GET", "/jobs?limit=100"),
  job: (id) => request("GET", `/jobs/${encodeURIComponent(id)}`),
  jobSpec: (id) => request("GET", `/jobs/${encodeURIComponent(id)}/spec`),
  jobResult: (id) => request("GET", `/jobs/${encodeURIComponent(id)}/result`),
  submitJob: (spec) => request("POST", "/jobs", spec),
  cancelJob: (id) => request("POST", `/jobs/${encodeURIComponent(id)}/cancel`),
  openapi: async () => {
    const response = await fetch("/openapi.json");
    if (!response.ok) throw new ApiError(response.status, "cannot load /openapi.json");
    return response.json();
  },
};
