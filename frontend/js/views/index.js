// Which view shows which analysis. Views export ``panels(result, spec)``.

import * as generic from "./generic.js";
import * as geometry from "./geometry.js";

const VIEWS = {
  geometry,
};

export function viewFor(analysis) {
  return VIEWS[analysis] ?? generic;
}
