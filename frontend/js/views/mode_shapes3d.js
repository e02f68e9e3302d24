// Animated 3-D mode shapes of rigid gear bodies drawn as rims (two faces and a spoke), with a
// mode selector, an amplitude slider and play/pause. Motions: translations in mm, rotations in
// rad about E1, E2, E3; a rim point at r from the centre moves by u + ω × r.

import { axis } from "../plot_helpers.js";

const RIM_POINTS = 49;

function rimPoints(body) {
  const points = [];
  for (const face of [-body.halfWidth, body.halfWidth]) {
    for (let i = 0; i < RIM_POINTS; i += 1) {
      const a = (2 * Math.PI * i) / (RIM_POINTS - 1);
      points.push([body.radius * Math.cos(a), body.radius * Math.sin(a), face]);
    }
    points.push([NaN, NaN, NaN]);
  }
  points.push([0, 0, -body.halfWidth], [0, 0, body.halfWidth], [NaN, NaN, NaN], [0, 0, 0], [body.radius, 0, 0]);
  return points;
}

function displaced(body, motion, scale) {
  const m = motion ?? { x: 0, y: 0, z: 0, phi: 0, theta: 0, beta: 0 };
  const xs = [];
  const ys = [];
  const zs = [];
  for (const [rx, ry, rz] of body.points) {
    const ux = m.x + m.theta * rz - m.beta * ry;
    const uy = m.y + m.beta * rx - m.phi * rz;
    const uz = m.z + m.phi * ry - m.theta * rx;
    xs.push(body.center[0] + rx + scale * ux);
    ys.push(body.center[1] + ry + scale * uy);
    zs.push(body.center[2] + rz + scale * uz);
  }
  return { x: xs, y: ys, z: zs };
}

function largestDisplacement(bodies, motions) {
  let largest = 0;
  for (const body of bodies) {
    const m = motions[body.name];
    if (!m) continue;
    const rotation = Math.hypot(m.phi, m.theta, m.beta) * Math.hypot(body.radius, body.halfWidth);
    largest = Math.max(largest, Math.hypot(m.x, m.y, m.z) + rotation);
  }
  return largest;
}

/**
 * A 3-D panel.
 * @param bodies [{name, center: [x, y, z] mm, radius mm, halfWidth mm, color}]
 * @param modes [{label, motions: {bodyName: {x, y, z, phi, theta, beta}}}]
 * @param fixed [{name, x, y, z, color}] lines drawn at rest (reference geometry), after the bodies
 */
export function modeShapePanel(id, title, bodies, modes, fixed = []) {
  const shaped = bodies.map((body) => ({ ...body, points: rimPoints(body) }));
  const size = Math.max(...bodies.map((body) => Math.hypot(...body.center) + body.radius));
  const state = { mode: 0, amplitude: 1, playing: true, phase: 0 };
  const scaleOf = () => {
    const largest = largestDisplacement(shaped, modes[state.mode].motions);
    return largest > 0 ? (0.15 * size * state.amplitude) / largest : 0;
  };
  const moving = (factor) =>
    shaped.map((body) => ({
      type: "scatter3d",
      mode: "lines",
      name: body.name,
      line: { color: body.color, width: 5 },
      ...displaced(body, modes[state.mode].motions[body.name], factor),
    }));
  const still = fixed.map((line) => ({ type: "scatter3d", mode: "lines", name: line.name, x: line.x, y: line.y, z: line.z, line: { color: line.color, width: 3, dash: "dash" } }));
  const moved = shaped.map((_, i) => i);
  const controls = document.createElement("div");
  controls.className = "controls";
  const select = document.createElement("select");
  select.className = "mode-select";
  select.setAttribute("aria-label", "mode");
  modes.forEach((mode, index) => {
    const option = document.createElement("option");
    option.value = String(index);
    option.textContent = mode.label;
    select.append(option);
  });
  const amplitude = document.createElement("input");
  amplitude.type = "range";
  amplitude.min = "0";
  amplitude.max = "3";
  amplitude.step = "0.1";
  amplitude.value = "1";
  amplitude.className = "amplitude";
  amplitude.setAttribute("aria-label", "amplitude");
  const play = document.createElement("button");
  play.type = "button";
  play.className = "play-pause";
  play.textContent = "Pause";
  const amplitudeLabel = document.createElement("label");
  amplitudeLabel.append("amplitude ", amplitude);
  controls.append("Mode ", select, amplitudeLabel, play);
  return {
    type: "plot",
    id,
    title,
    tall: true,
    controls,
    compare: false,
    data: [...moving(scaleOf()), ...still],
    layout: {
      scene: {
        aspectmode: "data",
        xaxis: axis("x [mm]"),
        yaxis: axis("y [mm]"),
        zaxis: axis("z (axial) [mm]"),
        camera: { eye: { x: 1.2, y: -1.4, z: 0.9 } },
      },
      margin: { l: 0, r: 0, t: 10, b: 0 },
      legend: { orientation: "h" },
    },
    after(div) {
      const draw = () => {
        const factor = scaleOf() * Math.sin(state.phase);
        const next = moving(factor);
        window.Plotly.restyle(div, { x: next.map((t) => t.x), y: next.map((t) => t.y), z: next.map((t) => t.z) }, moved);
      };
      const tick = () => {
        if (!div.isConnected) return;
        if (state.playing) {
          state.phase += Math.PI / 12;
          draw();
        }
        setTimeout(tick, 80);
      };
      select.addEventListener("change", () => {
        state.mode = Number(select.value);
        draw();
      });
      amplitude.addEventListener("input", () => {
        state.amplitude = Number(amplitude.value);
        draw();
      });
      play.addEventListener("click", () => {
        state.playing = !state.playing;
        play.textContent = state.playing ? "Pause" : "Play";
        div.dataset.playing = String(state.playing);
      });
      div.dataset.playing = "true";
      state.phase = Math.PI / 2;
      setTimeout(tick, 80);
    },
  };
}
