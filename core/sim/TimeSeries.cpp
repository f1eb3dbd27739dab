#include "core/sim/TimeSeries.h"

#include <array>
#include <utility>

namespace tmsarch {
namespace {

constexpr std::array<std::pair<Signal, const char*>, 22> kFixedHeaders{{
    {Signal::Time, "time_s"},
    {Signal::Mode, "mode"},
    {Signal::Speed, "speed_kmh"},
    {Signal::CabinAir, "T_cabin_C"},
    {Signal::CabinSetpoint, "T_setpoint_C"},
    {Signal::Battery, "T_battery_C"},
    {Signal::BatterySoc, "SOC"},
    {Signal::DrivetrainMax, "T_DT_max_C"},
    {Signal::CompressorPower, "P_compressor_W"},
    {Signal::CompressorSpeed, "compressor_speed"},
    {Signal::CompressorDemand, "compressor_demand"},
    {Signal::PumpPower, "P_pumps_W"},
    {Signal::FanPower, "P_fans_W"},
    {Signal::HeaterPower, "P_heaters_W"},
    {Signal::HeatingCop, "COP"},
    {Signal::CondensingTemperature, "T_c_C"},
    {Signal::EvaporatingTemperature, "T_e_C"},
    {Signal::CondenserHeat, "Q_LCC_W"},
    {Signal::ChillerHeat, "Q_CHL_W"},
    {Signal::BatteryJouleHeat, "Q_battery_joule_W"},
    {Signal::CabinHeat, "Q_cabin_W"},
    {Signal::BatteryHeat, "Q_battery_W"},
}};

struct Pattern {
  Signal signal;
  const char* prefix;
  const char* suffix;
};
constexpr std::array<Pattern, 3> kPatterns{{
    {Signal::LumpTemperature, "T_", "_C"},
    {Signal::ElementFlow, "q_", "_Lpm"},
    {Signal::BoundaryHeat, "Q_in_", "_W"},
}};

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

SeriesColumn seriesColumn(Signal signal, const std::string& subject, double capacity) {
  for (const auto& [sig, header] : kFixedHeaders)
    if (sig == signal) return {signal, subject, header, capacity};
  for (const Pattern& p : kPatterns)
    if (p.signal == signal) return {signal, subject, std::string(p.prefix) + subject + p.suffix, capacity};
  return {signal, subject, subject, capacity};
}

SeriesColumn columnFromHeader(const std::string& header) {
  for (const auto& [sig, name] : kFixedHeaders)
    if (header == name) return {sig, "", header, 0};
  for (const Pattern& p : kPatterns) {
    const std::string prefix = p.prefix, suffix = p.suffix;
    if (header.size() > prefix.size() + suffix.size() && header.rfind(prefix, 0) == 0 && endsWith(header, suffix))
      return {p.signal, header.substr(prefix.size(), header.size() - prefix.size() - suffix.size()), header, 0};
  }
  return {Signal::Other, header, header, 0};
}

int TimeSeries::find(Signal signal, const std::string& subject) const {
  for (std::size_t c = 0; c < columns.size(); ++c)
    if (columns[c].signal == signal && columns[c].subject == subject) return static_cast<int>(c);
  return -1;
}

std::vector<double> TimeSeries::values(Signal signal, const std::string& subject) const {
  std::vector<double> out;
  const int c = find(signal, subject);
  if (c < 0) return out;
  out.reserve(rows.size());
  for (const auto& row : rows) out.push_back(static_cast<std::size_t>(c) < row.size() ? row[c] : 0.0);
  return out;
}

}  // namespace tmsarch
