#include "core/study/ScenarioResultKeys.h"

namespace tmsarch {

const std::vector<ScenarioResultNumber>& scenarioResultNumbers() {
  static const std::vector<ScenarioResultNumber> kNumbers = {
      {"delta_T_cabin", &ScenarioResult::deltaT_cabin_K},
      {"delta_T_battery", &ScenarioResult::deltaT_battery_K},
      {"battery_rise", &ScenarioResult::batteryRise_K},
      {"energy_kWh", &ScenarioResult::energy_kWh},
      {"compressor_energy_kWh", &ScenarioResult::compressorEnergy_kWh},
      {"pump_energy_kWh", &ScenarioResult::pumpEnergy_kWh},
      {"heater_energy_kWh", &ScenarioResult::heaterEnergy_kWh},
      {"fan_energy_kWh", &ScenarioResult::fanEnergy_kWh},
      {"t_comfort_C", &ScenarioResult::tComfort_C},
      {"mean_cop", &ScenarioResult::meanCop},
      {"energy_balance_residual", &ScenarioResult::energyBalanceResidual},
      // Written since the per-mode metrics were.
      {"audit_residual", &ScenarioResult::auditResidual, true},
      {"final_soc", &ScenarioResult::finalSoc, true},
  };
  return kNumbers;
}

}  // namespace tmsarch
