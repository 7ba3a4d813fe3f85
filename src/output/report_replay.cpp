#include "src/output/report_replay.h"

#include <charconv>
#include <cmath>
#include <vector>

#include "src/core/conventions.h"
#include "src/core/output_files.h"
#include "src/output/report.h"
#include "src/output/report_assets.h"

namespace shipmotion {

namespace {

// 7 significant digits: positions to 0.1 mm on a 1 km scale, enough for a picture
void appendNumber(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, 7);
  out.append(buffer, r.ptr);
}

template <typename Get>
std::string array(size_t n, Get get) {
  std::string out = "[";
  for (size_t i = 0; i < n; ++i) {
    if (i) out += ',';
    appendNumber(out, get(i));
  }
  return out + "]";
}

std::string vec3(const Vector3& v) {
  return array(3, [&](size_t i) { return v[static_cast<int>(i)]; });
}

std::string jsonText(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '<')
      out += "\\u003c";
    else if (static_cast<unsigned char>(c) >= 0x20)
      out += c;
  }
  return out + "\"";
}

std::string replayJson(const RunRecord& run, size_t max_frames) {
  const HullMesh& mesh = *run.model.vessel.mesh;
  std::string json = "{\"name\":" + jsonText(run.scenario.name);
  json += ",\"hull\":{\"vertices\":" + array(3 * mesh.vertices.size(), [&](size_t i) {
            return mesh.vertices[i / 3][static_cast<int>(i % 3)];
          });
  json += ",\"triangles\":[";
  for (size_t i = 0; i < mesh.triangles.size(); ++i)
    for (int k = 0; k < 3; ++k) json += (i || k ? "," : "") + std::to_string(mesh.triangles[i][k]);
  json += "]}";
  // the poses: every stride-th row and the last
  const std::vector<OutputRow>& rows = run.result.rows;
  std::vector<size_t> picked;
  const size_t stride = rows.size() > max_frames ? (rows.size() + max_frames - 1) / max_frames : 1;
  for (size_t i = 0; i < rows.size(); i += stride) picked.push_back(i);
  if (!rows.empty() && picked.back() != rows.size() - 1) picked.push_back(rows.size() - 1);
  const auto column = [&](auto get) {
    return array(picked.size(), [&](size_t i) { return get(rows[picked[i]]); });
  };
  json += ",\"frames\":{\"t\":" + column([](const OutputRow& r) { return r.time; });
  const char* names[6] = {"x", "y", "z", "roll", "pitch", "yaw"};
  for (int d = 0; d < 6; ++d)
    json += ",\"" + std::string(names[d]) +
            "\":" + column([d](const OutputRow& r) { return r.eta[d]; });
  json += ",\"draft\":" + column([](const OutputRow& r) { return r.draft_mid; });
  json += "}";
  const CargoPlan& plan = *run.model.plan;
  json += ",\"cargo\":[";
  for (size_t i = 0; i < plan.getItems().size(); ++i) {
    const CargoItem& item = plan.getItems()[i];
    const CargoSpec* spec = nullptr;
    for (const CargoSpec& s : run.scenario.cargo)
      if (s.name == item.name) spec = &s;
    json += std::string(i ? "," : "") + "{\"name\":" + jsonText(item.name) +
            ",\"p\":" + vec3(item.properties.p_BG) +
            ",\"size\":" + (spec ? vec3(spec->size) : vec3(Vector3(2.0, 2.0, 2.0))) + ",\"load\":" +
            array(2, [&](size_t k) { return k ? item.load.duration : item.load.time; }) +
            ",\"unload\":" +
            (item.unload
                 ? array(2, [&](size_t k) { return k ? item.unload->duration : item.unload->time; })
                 : std::string("null")) +
            ",\"ship_crane\":" + (item.crane == CargoItem::Crane::kShip ? "true" : "false") + "}";
  }
  json += "],\"tanks\":[";
  for (size_t k = 0; k < plan.getTanks().size(); ++k) {
    const BallastTank& tank = plan.getTanks()[k];
    json += std::string(k ? "," : "") + "{\"name\":" + jsonText(tank.name) +
            ",\"centre\":" + vec3(tank.centre) + ",\"size\":" + vec3(tank.size) + ",\"volume\":" +
            array(picked.size(),
                  [&](size_t i) {
                    return plan.getTankVolume(static_cast<int>(k), rows[picked[i]].time);
                  }) +
            "}";
  }
  json += "]";
  const WaveSpec& waves = run.scenario.environment.waves;
  if (waves.type == WaveSpec::Type::kRegular) {
    json += ",\"waves\":{\"type\":\"regular\",\"amplitude\":";
    appendNumber(json, waves.amplitude);
    json += ",\"period\":";
    appendNumber(json, waves.period);
    json += ",\"heading\":";
    appendNumber(json, waves.heading);
    json += ",\"phase\":";
    appendNumber(json, waves.phase);
    json += ",\"depth\":";
    appendNumber(json, waves.water_depth);
    json += ",\"gravity\":";
    appendNumber(json, run.scenario.environment.gravity);
    json += "}";
  } else {
    json += std::string(",\"waves\":{\"type\":\"") +
            (waves.type == WaveSpec::Type::kNone ? "calm" : "irregular") + "\"}";
  }
  return json + "}";
}

const char* kReplayStyle = R"(<style>
#view{width:100%;height:560px;background:#dfeaf2;position:relative}#view canvas{display:block}
#controls{margin:.5em 0;display:flex;gap:.8em;align-items:center;flex-wrap:wrap}
#slider{flex:1;min-width:200px}#readout{font-variant-numeric:tabular-nums}
#readout td{padding:.1em .6em}
</style>
)";

}  // namespace

std::string renderReplay(const RunRecord& run, size_t max_frames) {
  const std::string title = "shipmotion replay: " + run.scenario.name;
  std::string html = renderPageHead(title, kReplayStyle);
  html += "<body>\n<h1>" + escapeHtml(title) + "</h1>\n";
  html +=
      "<p>The hull from its mesh, moving as timeseries.csv says; cargo items appear on the "
      "hook at the start of their hand-over and land as their weight is transferred; tanks "
      "show their water. Drag to turn the view, wheel to zoom. Angles can be exaggerated for "
      "the eye (the numbers are the run's). The report: <a href=\"report.html\">report.html</a>."
      "</p>\n";
  html +=
      "<div id=\"controls\"><button id=\"play\">play</button> speed <select id=\"speed\">"
      "<option>1</option><option>2</option><option>5</option><option selected>10</option>"
      "<option>20</option><option>50</option><option>100</option></select>x real time"
      " <input id=\"slider\" type=\"range\" min=\"0\" max=\"1000\" value=\"0\"> angles x "
      "<select id=\"exaggerate\"><option>1</option><option>5</option><option selected>10"
      "</option></select></div>\n";
  html +=
      "<table id=\"readout\"><tr><th>time (s)</th><th>heel (deg)</th><th>trim (deg)</th>"
      "<th>draft at midship (m)</th><th>items on the hook</th></tr><tr><td id=\"r-time\"></td>"
      "<td id=\"r-heel\"></td><td id=\"r-trim\"></td><td id=\"r-draft\"></td>"
      "<td id=\"r-hook\"></td></tr></table>\n<div id=\"view\"></div>\n<p id=\"water-note\"></p>\n";
  html += "<script id=\"shipmotion-replay\" type=\"application/json\">" +
          replayJson(run, max_frames) + "</script>\n<script>\n" + reportAsset("three.js") +
          "\n</script>\n<script>\n" + reportAsset("replay.js") + "\n</script>\n</body>\n</html>\n";
  return html;
}

void writeReplay(const std::string& path, const RunRecord& run) {
  writeFileAtomic(path, renderReplay(run));
}

}  // namespace shipmotion
