#include "src/output/replay_data.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "src/core/conventions.h"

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

std::string number(double v) {
  std::string out;
  appendNumber(out, v);
  return out;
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

// x y z of a vector per frame, interleaved
template <typename Get>
std::string vec3PerFrame(size_t frames, Get get) {
  return array(3 * frames, [&](size_t i) { return get(i / 3)[static_cast<int>(i % 3)]; });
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

struct Frames {
  const std::vector<OutputRow>& rows;
  std::vector<size_t> picked;
  const OutputRow& row(size_t i) const { return rows[picked[i]]; }
  size_t size() const { return picked.size(); }
};

std::string hullJson(const HullMesh& mesh) {
  std::string json = "{\"vertices\":" + array(3 * mesh.vertices.size(), [&](size_t i) {
                       return mesh.vertices[i / 3][static_cast<int>(i % 3)];
                     });
  json += ",\"triangles\":[";
  for (size_t i = 0; i < mesh.triangles.size(); ++i)
    for (int k = 0; k < 3; ++k) json += (i || k ? "," : "") + std::to_string(mesh.triangles[i][k]);
  return json + "]}";
}

std::string framesJson(const Frames& f) {
  const auto column = [&](auto get) {
    return array(f.size(), [&](size_t i) { return get(f.row(i)); });
  };
  std::string json = "{\"t\":" + column([](const OutputRow& r) { return r.time; });
  const char* names[6] = {"x", "y", "z", "roll", "pitch", "yaw"};
  for (int d = 0; d < 6; ++d)
    json += ",\"" + std::string(names[d]) +
            "\":" + column([d](const OutputRow& r) { return r.eta[d]; });
  json += ",\"draft\":" + column([](const OutputRow& r) { return r.draft_mid; });
  return json + "}";
}

std::string handOver(const HandOver& h) {
  return "[" + number(h.time) + "," + number(h.duration) + "]";
}

// the lift (index into lifts) that carries cargo item `item`, -1 for none
int liftOfItem(const LiftPlan* lifts, int item) {
  if (!lifts) return -1;
  for (size_t i = 0; i < lifts->lifts.size(); ++i)
    if (lifts->lifts[i].item == item) return static_cast<int>(i);
  return -1;
}

std::string cargoJson(const RunRecord& run) {
  const CargoPlan& plan = *run.model.plan;
  const LiftPlan* lifts = run.model.vessel.lifts.get();
  std::string json = "[";
  for (size_t i = 0; i < plan.getItems().size(); ++i) {
    const CargoItem& item = plan.getItems()[i];
    const CargoSpec* spec = nullptr;
    for (const CargoSpec& s : run.scenario.cargo)
      if (s.name == item.name) spec = &s;
    json += std::string(i ? "," : "") + "{\"name\":" + jsonText(item.name) +
            ",\"p\":" + vec3(item.properties.p_BG) +
            ",\"size\":" + (spec ? vec3(spec->size) : vec3(Vector3(2.0, 2.0, 2.0))) +
            ",\"load\":" + handOver(item.load) +
            ",\"unload\":" + (item.unload ? handOver(*item.unload) : std::string("null")) +
            ",\"ship_crane\":" + (item.crane == CargoItem::Crane::kShip ? "true" : "false") +
            ",\"lift\":" + std::to_string(liftOfItem(lifts, static_cast<int>(i))) + "}";
  }
  return json + "]";
}

std::string tanksJson(const CargoPlan& plan, const Frames& f) {
  std::string json = "[";
  for (size_t k = 0; k < plan.getTanks().size(); ++k) {
    const BallastTank& tank = plan.getTanks()[k];
    json +=
        std::string(k ? "," : "") + "{\"name\":" + jsonText(tank.name) +
        ",\"centre\":" + vec3(tank.centre) + ",\"size\":" + vec3(tank.size) + ",\"volume\":" +
        array(f.size(),
              [&](size_t i) { return plan.getTankVolume(static_cast<int>(k), f.row(i).time); }) +
        "}";
  }
  return json + "]";
}

std::string cranesJson(const LiftPlan* lifts, const Frames& f) {
  std::string json = "[";
  if (!lifts) return json + "]";
  for (size_t c = 0; c < lifts->cranes.size(); ++c) {
    const ShipCrane& crane = lifts->cranes[c];
    json += std::string(c ? "," : "") + "{\"name\":" + jsonText(crane.name) +
            ",\"pedestal\":" + vec3(crane.p_B_pedestal) + ",\"tip\":" +
            vec3PerFrame(f.size(), [&](size_t i) { return crane.calcTip(f.row(i).time); }) + "}";
  }
  return json + "]";
}

// the wire's ends in W per frame, from the rows' wire readings (a row without one: the
// previous frame's, so that a landed lift keeps its last place)
std::string liftsJson(const LiftPlan* lifts, const Frames& f) {
  std::string json = "[";
  if (!lifts) return json + "]";
  for (size_t l = 0; l < lifts->lifts.size(); ++l) {
    const SuspendedLoad& lift = lifts->lifts[l];
    const auto reading = [&](size_t i) {
      const std::vector<WireReading>& wires = f.row(i).wires;
      return l < wires.size() ? wires[l] : WireReading();
    };
    json +=
        std::string(l ? "," : "") + "{\"item\":" + std::to_string(lift.item) +
        ",\"crane\":" + std::to_string(lift.crane) + ",\"start\":" + number(lift.start) +
        ",\"end\":" + number(lift.end()) + ",\"release\":" + number(lift.release) +
        ",\"hook\":" + vec3PerFrame(f.size(), [&](size_t i) { return reading(i).p_W_hook; }) +
        ",\"load\":" + vec3PerFrame(f.size(), [&](size_t i) { return reading(i).p_W_load; }) +
        ",\"slack\":" + array(f.size(), [&](size_t i) { return reading(i).slack ? 1.0 : 0.0; }) +
        "}";
  }
  return json + "]";
}

const char* waveType(WaveSpec::Type type) {
  switch (type) {
    case WaveSpec::Type::kNone: return "calm";
    case WaveSpec::Type::kRegular: return "regular";
    case WaveSpec::Type::kJonswap: return "JONSWAP";
    case WaveSpec::Type::kPiersonMoskowitz: return "Pierson-Moskowitz";
  }
  return "calm";
}

std::string wavesJson(const RunRecord& run) {
  const WaveSpec& spec = run.scenario.environment.waves;
  const WaveField* field = run.model.waves.get();
  std::string json = "{\"type\":\"" + std::string(field ? waveType(spec.type) : "calm") + "\"";
  if (!field) return json + ",\"components\":[],\"components_total\":0}";
  const std::vector<WaveComponent> drawn =
      pickReplayWaveComponents(*field, kReplayMaxWaveComponents);
  double all = 0.0, kept = 0.0;
  for (const WaveComponent& c : field->getComponents()) all += std::abs(c.amplitude);
  for (const WaveComponent& c : drawn) kept += std::abs(c.amplitude);
  json += ",\"components\":[";
  for (size_t j = 0; j < drawn.size(); ++j) {
    const WaveComponent& c = drawn[j];
    json += std::string(j ? "," : "") + "[" + number(c.amplitude) + "," + number(c.omega) + "," +
            number(c.wave_number * std::cos(c.heading)) + "," +
            number(c.wave_number * std::sin(c.heading)) + "," + number(c.phase) + "]";
  }
  json += "],\"components_total\":" + std::to_string(field->getComponents().size()) +
          ",\"dropped_amplitude\":" + number(std::max(0.0, all - kept)) +
          ",\"ramp_time\":" + number(field->getRampTime());
  if (spec.type == WaveSpec::Type::kRegular)
    json += ",\"amplitude\":" + number(spec.amplitude) + ",\"period\":" + number(spec.period);
  else
    json += ",\"Hs\":" + number(spec.significant_height) + ",\"Tp\":" + number(spec.peak_period);
  return json + "}";
}

}  // namespace

std::vector<WaveComponent> pickReplayWaveComponents(const WaveField& waves, size_t max_components) {
  std::vector<WaveComponent> out = waves.getComponents();
  // stable: equal amplitudes keep their order of frequency
  std::stable_sort(out.begin(), out.end(), [](const WaveComponent& a, const WaveComponent& b) {
    return std::abs(a.amplitude) > std::abs(b.amplitude);
  });
  if (out.size() > max_components) out.resize(max_components);
  return out;
}

std::vector<size_t> pickReplayFrames(size_t rows, size_t max_frames) {
  std::vector<size_t> picked;
  if (rows == 0) return picked;
  const size_t stride =
      rows > max_frames && max_frames > 0 ? (rows + max_frames - 1) / max_frames : 1;
  for (size_t i = 0; i < rows; i += stride) picked.push_back(i);
  if (picked.back() != rows - 1) picked.push_back(rows - 1);
  return picked;
}

std::string makeReplayJson(const RunRecord& run, size_t max_frames) {
  const Frames f{run.result.rows, pickReplayFrames(run.result.rows.size(), max_frames)};
  const LiftPlan* lifts = run.model.vessel.lifts.get();
  return "{\"name\":" + jsonText(run.scenario.name) +
         ",\"hull\":" + hullJson(*run.model.vessel.mesh) + ",\"frames\":" + framesJson(f) +
         ",\"cargo\":" + cargoJson(run) + ",\"tanks\":" + tanksJson(*run.model.plan, f) +
         ",\"cranes\":" + cranesJson(lifts, f) + ",\"lifts\":" + liftsJson(lifts, f) +
         ",\"waves\":" + wavesJson(run) + "}";
}

}  // namespace shipmotion
