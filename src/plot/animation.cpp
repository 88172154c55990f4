#include "eom/plot/animation.hpp"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "eom/core/check.hpp"
#include "eom/algorithm/contact.hpp"
#include "eom/algorithm/kinematics.hpp"
#include "xml_escape.hpp"

namespace eom {
namespace {

// The page; the data replace the marker comment. Drawing and controls only:
// every position is computed by eom.
constexpr const char* kPage = R"PAGE(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>@@TITLE@@</title>
<style>
body { font-family: sans-serif; margin: 16px; color: #222; }
#view { border: 1px solid #999; background: #fff; display: block; }
#controls { margin-top: 8px; display: flex; gap: 12px; align-items: center; }
#slider { width: 600px; }
</style></head>
<body>
<h3 id="title"></h3>
<canvas id="view" width="900" height="480"></canvas>
<div id="controls">
  <button id="play">Pause</button>
  <input id="slider" type="range" min="0" value="0" step="1">
  <span id="time"></span>
  <label>speed <select id="speed"><option>0.25</option><option>0.5</option><option selected>1</option><option>2</option></select></label>
</div>
<pre id="status"></pre>
<script id="data" type="application/json">@@DATA@@</script>
<script>
"use strict";
const D = JSON.parse(document.getElementById("data").textContent);
document.getElementById("title").textContent = D.title;
const canvas = document.getElementById("view"), ctx = canvas.getContext("2d");
const slider = document.getElementById("slider"), play = document.getElementById("play");
slider.max = D.t.length - 1;
// a fixed scale for the whole motion: the robot's extent plus margins
let ymin = Infinity, ymax = -Infinity, span = 0;
for (const f of D.points) {
  let xlo = Infinity, xhi = -Infinity;
  for (const p of f) { ymin = Math.min(ymin, p[1]); ymax = Math.max(ymax, p[1]); xlo = Math.min(xlo, p[0]); xhi = Math.max(xhi, p[0]); }
  span = Math.max(span, xhi - xlo);
}
if (D.ground) ymin = Math.min(ymin, D.ground.height_at_center);
const height = Math.max(ymax - ymin, 1e-3), scale = Math.min(canvas.height * 0.8 / height, canvas.width * 0.6 / Math.max(span, 1e-3));
let frame = 0, playing = true, wall = null, sim = D.t[0], drawn = 0, frames_drawn = 0;
function draw(k) {
  const f = D.points[k];
  let cx = 0;
  for (const p of f) cx += p[0];
  cx /= f.length;  // the camera follows the robot
  const X = x => canvas.width / 2 + (x - cx) * scale, Y = y => canvas.height * 0.9 - (y - ymin) * scale;
  ctx.fillStyle = "#fff"; ctx.fillRect(0, 0, canvas.width, canvas.height);
  if (D.ground) {  // the ground line and ticks every metre, so that progress shows
    const g = D.ground, x0 = cx - canvas.width / scale, x1 = cx + canvas.width / scale;
    ctx.strokeStyle = "#6b4f2a"; ctx.lineWidth = 3; ctx.beginPath();
    ctx.moveTo(X(x0), Y(g.y0 + g.slope * x0)); ctx.lineTo(X(x1), Y(g.y0 + g.slope * x1)); ctx.stroke();
    ctx.lineWidth = 1; ctx.fillStyle = "#6b4f2a"; ctx.font = "11px sans-serif";
    for (let m = Math.ceil(x0); m <= x1; m++) {
      ctx.beginPath(); ctx.moveTo(X(m), Y(g.y0 + g.slope * m)); ctx.lineTo(X(m), Y(g.y0 + g.slope * m) + 8); ctx.stroke();
      ctx.fillText(m + " m", X(m) + 2, Y(g.y0 + g.slope * m) + 18);
    }
  }
  for (const s of D.segments) {
    ctx.strokeStyle = s[2]; ctx.lineWidth = s[3]; ctx.lineCap = "round";
    ctx.beginPath(); ctx.moveTo(X(f[s[0]][0]), Y(f[s[0]][1])); ctx.lineTo(X(f[s[1]][0]), Y(f[s[1]][1])); ctx.stroke();
  }
  for (const d of D.dots) {
    ctx.fillStyle = d[1]; ctx.beginPath(); ctx.arc(X(f[d[0]][0]), Y(f[d[0]][1]), d[2], 0, 2 * Math.PI); ctx.fill();
  }
  if (D.forces) {  // the contact forces on the robot, arrows from the points
    ctx.strokeStyle = "#e07b00"; ctx.fillStyle = "#e07b00"; ctx.lineWidth = 2;
    D.forces[k].forEach((F, c) => {
      const len = Math.hypot(F[0], F[1]) * D.force_scale;
      if (len < 1e-6) return;
      const p = f[D.first_contact_point + c], x0 = X(p[0]), y0 = Y(p[1]);
      const x1 = X(p[0] + F[0] * D.force_scale), y1 = Y(p[1] + F[1] * D.force_scale), a = Math.atan2(y1 - y0, x1 - x0);
      ctx.beginPath(); ctx.moveTo(x0, y0); ctx.lineTo(x1, y1); ctx.stroke();
      ctx.beginPath(); ctx.moveTo(x1, y1); ctx.lineTo(x1 - 9 * Math.cos(a - 0.4), y1 - 9 * Math.sin(a - 0.4));
      ctx.lineTo(x1 - 9 * Math.cos(a + 0.4), y1 - 9 * Math.sin(a + 0.4)); ctx.closePath(); ctx.fill();
    });
    ctx.fillText("contact force: " + D.force_legend, 10, 38);
  }
  ctx.fillStyle = "#222"; ctx.font = "14px sans-serif";
  ctx.fillText("t = " + D.t[k].toFixed(3) + " s", 10, 20);
  document.getElementById("time").textContent = "t = " + D.t[k].toFixed(3) + " s / " + D.t[D.t.length - 1].toFixed(3) + " s";
  slider.value = k;
  // for tests and the curious: what was drawn
  const pixels = ctx.getImageData(0, 0, canvas.width, canvas.height).data;
  drawn = 0;
  for (let i = 0; i < pixels.length; i += 4) if (pixels[i] < 200 || pixels[i + 1] < 200 || pixels[i + 2] < 200) drawn++;
  frames_drawn++;
  document.getElementById("status").textContent = "frame " + k + " of " + D.t.length + ", frames drawn " + frames_drawn + ", pixels drawn " + drawn;
}
function tick(now) {
  if (playing) {
    if (wall !== null) sim += (now - wall) / 1000 * parseFloat(document.getElementById("speed").value);
    wall = now;
    if (sim > D.t[D.t.length - 1]) sim = D.t[0];  // loop
    while (frame + 1 < D.t.length && D.t[frame + 1] <= sim) frame++;
    if (D.t[frame] > sim) frame = 0;
    draw(frame);
  }
  requestAnimationFrame(tick);
}
play.onclick = () => { playing = !playing; play.textContent = playing ? "Pause" : "Play"; wall = null; sim = D.t[frame]; };
slider.oninput = () => { frame = parseInt(slider.value); sim = D.t[frame]; wall = null; draw(frame); };
// #t=1.5 opens the page paused at that time
const m = /t=([0-9.]+)/.exec(location.hash);
if (m) { playing = false; play.textContent = "Play"; sim = parseFloat(m[1]); while (frame + 1 < D.t.length && D.t[frame + 1] <= sim) frame++; }
draw(frame);
requestAnimationFrame(tick);
</script></body></html>
)PAGE";

std::string replace(std::string s, const std::string& marker, const std::string& with) {
  const std::size_t at = s.find(marker);
  return at == std::string::npos ? s : s.replace(at, marker.size(), with);
}

}  // namespace

std::string html_animation(const Model& model, const std::vector<double>& t, const std::vector<Eigen::VectorXd>& q,
                           const AnimationScene& scene) {
  if (t.size() != q.size() || t.empty()) throw ArgumentError("html_animation: one configuration per time, at least one");
  // the drawing plane: up against gravity, across along world x (or y)
  Vec3<double> up = model.gravity.norm() > 0 ? Vec3<double>(-model.gravity.normalized()) : Vec3<double>::UnitZ();
  Vec3<double> across = Vec3<double>::UnitX() - up.x() * up;
  if (across.norm() < 1e-9) across = Vec3<double>::UnitY() - up.y() * up;
  across.normalize();

  // the points drawn: each link's frame origin, its centre of mass, its contact points
  const int nlink = model.nlink;
  std::vector<int> com_point(static_cast<std::size_t>(nlink), -1);
  int npoint = nlink;
  for (int l = 0; l < nlink; ++l) {
    if (model.link_mass[l] > 0 && model.link_com[l].norm() > 1e-9) com_point[static_cast<std::size_t>(l)] = npoint++;
  }
  const int first_contact_point = npoint;
  npoint += model.ncontact;

  nlohmann::json segments = nlohmann::json::array(), dots = nlohmann::json::array();
  const char* kLink = "#1f4e8c";
  for (int l = 0; l < nlink; ++l) {
    const int parent = model.link_parent[l];
    // joint to joint; a sliding or free joint is no bar of the robot (a planar hip's x, y)
    const bool bar = model.joint_type[l] == JointType::kRevolute || model.joint_type[l] == JointType::kFixed;
    if (parent >= 0 && bar) segments.push_back({parent, l, "#555", 3});
    bool drawn = false;
    for (int c = 0; c < model.ncontact; ++c) {
      if (model.contact_link[static_cast<std::size_t>(c)] == l) {
        segments.push_back({l, first_contact_point + c, kLink, 5});  // a leg to its foot
        dots.push_back({first_contact_point + c, "#d62728", 5});
        drawn = true;
      }
    }
    if (com_point[static_cast<std::size_t>(l)] >= 0) {
      if (!drawn) segments.push_back({l, com_point[static_cast<std::size_t>(l)], kLink, 5});  // out to the centre of mass
      const double radius = 3 + 2 * std::cbrt(model.link_mass[l]);
      dots.push_back({com_point[static_cast<std::size_t>(l)], "#2ca02c", radius});
    } else if (model.link_mass[l] > 0) {
      dots.push_back({l, "#2ca02c", 3 + 2 * std::cbrt(model.link_mass[l])});  // a point mass at the frame
    }
  }

  Data data(model);
  nlohmann::json points = nlohmann::json::array();
  for (const Eigen::VectorXd& qk : q) {
    detail::check_size("html_animation", "q", qk.size(), "nq", model.nq);
    compute_forward_kinematics(model, data, qk);
    nlohmann::json f = nlohmann::json::array();
    const auto add = [&](const Vec3<double>& p) { f.push_back({across.dot(p), up.dot(p)}); };
    for (int l = 0; l < nlink; ++l) add(data.link_p_WL[l]);
    for (int l = 0; l < nlink; ++l) {
      if (com_point[static_cast<std::size_t>(l)] >= 0) add(data.link_p_WL[l] + data.link_R_WL[l] * model.link_com[l]);
    }
    for (int c = 0; c < model.ncontact; ++c) add(contact_point_W(model, data, c));
    points.push_back(f);
  }

  nlohmann::json d;
  d["title"] = scene.title;
  d["t"] = t;
  d["points"] = points;
  d["segments"] = segments;
  d["dots"] = dots;
  d["events"] = scene.events;
  if (!scene.contact_force.empty()) {
    if (scene.contact_force.size() != t.size()) throw ArgumentError("html_animation: one set of contact forces per time");
    nlohmann::json forces = nlohmann::json::array();
    double largest = 0, lo = INFINITY, hi = -INFINITY;
    for (std::size_t k = 0; k < t.size(); ++k) {
      detail::check_size("html_animation", "contact_force", scene.contact_force[k].size(), "ncontact_row", model.ncontact_row);
      nlohmann::json f = nlohmann::json::array();
      for (int c = 0; c < model.ncontact; ++c) {
        Vec3<double> F = Vec3<double>::Zero();
        for (int r = 0; r < contact_dim(model.contact_type[static_cast<std::size_t>(c)]); ++r) F[r] = scene.contact_force[k][model.contact_row[static_cast<std::size_t>(c)] + r];
        f.push_back({across.dot(F), up.dot(F)});
        largest = std::max(largest, F.norm());
      }
      forces.push_back(f);
    }
    for (const auto& frame : points) {
      for (const auto& p : frame) {
        lo = std::min(lo, p[1].get<double>());
        hi = std::max(hi, p[1].get<double>());
      }
    }
    if (largest > 0 && std::isfinite(largest)) {
      d["forces"] = forces;
      d["force_scale"] = std::max(hi - lo, 0.1) / 3 / largest;  // m per N
      d["first_contact_point"] = first_contact_point;
      d["force_legend"] = fmt::format("{:.4g} N at the longest", largest);
    }
  }
  if (scene.ground_normal.norm() > 0) {
    // the ground's line in the drawing plane: height = y0 + slope * across
    const Vec3<double> n = scene.ground_normal.normalized();
    const double nu = n.dot(up), na = n.dot(across), c = n.dot(scene.ground_point);
    if (std::abs(nu) > 1e-9) d["ground"] = {{"y0", c / nu}, {"slope", -na / nu}, {"height_at_center", c / nu}};
  }
  // JSON inside <script>: "</" must not close it
  std::string json = d.dump();
  for (std::size_t at = json.find("</"); at != std::string::npos; at = json.find("</", at + 2)) json.replace(at, 2, "<\\/");
  return replace(replace(kPage, "@@TITLE@@", detail::xml_escape(scene.title)), "@@DATA@@", json);
}

}  // namespace eom
