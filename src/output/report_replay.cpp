#include "src/output/report_replay.h"

#include "src/core/output_files.h"
#include "src/output/replay_data.h"
#include "src/output/report.h"
#include "src/output/report_assets.h"

namespace shipmotion {

namespace {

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
      "hook at the start of their hand-over and land as their weight is transferred; a load "
      "lifted on a wire hangs from the ship's crane's boom tip (or the quay's hook), swings as "
      "the run says and is landed at its release; tanks show their water; the sea is the "
      "incident wave. Drag to turn the view, wheel to zoom. Angles and wave heights can be "
      "exaggerated for the eye (the numbers are the run's). The report: <a "
      "href=\"report.html\">report.html</a>."
      "</p>\n";
  html +=
      "<div id=\"controls\"><button id=\"play\">play</button> speed <select id=\"speed\">"
      "<option>1</option><option>2</option><option>5</option><option selected>10</option>"
      "<option>20</option><option>50</option><option>100</option></select>x real time"
      " <input id=\"slider\" type=\"range\" min=\"0\" max=\"1000\" value=\"0\"> angles x "
      "<select id=\"exaggerate\"><option>1</option><option>5</option><option selected>10"
      "</option></select> wave heights x <select id=\"wave-exaggerate\"><option>1</option>"
      "<option selected>5</option><option>10</option></select></div>\n";
  html +=
      "<table id=\"readout\"><tr><th>time (s)</th><th>heel (deg)</th><th>trim (deg)</th>"
      "<th>draft at midship (m)</th><th>items on the hook</th></tr><tr><td id=\"r-time\"></td>"
      "<td id=\"r-heel\"></td><td id=\"r-trim\"></td><td id=\"r-draft\"></td>"
      "<td id=\"r-hook\"></td></tr></table>\n<div id=\"view\"></div>\n<p id=\"water-note\"></p>\n";
  html += "<script id=\"shipmotion-replay\" type=\"application/json\">" +
          makeReplayJson(run, max_frames) + "</script>\n<script>\n" + reportAsset("three.js") +
          "\n</script>\n<script>\n" + reportAsset("replay.js") + "\n</script>\n</body>\n</html>\n";
  return html;
}

void writeReplay(const std::string& path, const RunRecord& run) {
  writeFileAtomic(path, renderReplay(run));
}

}  // namespace shipmotion
