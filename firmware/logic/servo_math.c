#include "servo_math.h"

#include "fw_config.h"

uint16_t fw_servo_pulse_us(int16_t cdeg, const pl_config *cfg) {
  /* pulse = center + cdeg * us_per_10deg / 1000, rounded to nearest */
  int32_t delta = (int32_t)cdeg * (int32_t)cfg->us_per_10deg;
  int32_t pulse;
  delta = delta >= 0 ? (delta + 500) / 1000 : -((-delta + 500) / 1000);
  pulse = (int32_t)cfg->pulse_center_us + delta;
  if (pulse < (int32_t)cfg->pulse_min_us) pulse = cfg->pulse_min_us;
  if (pulse > (int32_t)cfg->pulse_max_us) pulse = cfg->pulse_max_us;
  return (uint16_t)pulse;
}

uint32_t fw_servo_max_step_q8(const pl_config *cfg) {
  /* us per second = slew_cdeg_per_s * us_per_10deg / 1000; per period / 50 */
  /* slew (<= 65535) x gain (<= 1000) fits 32 bits; scale to q8 after dividing */
  const uint32_t us_per_s_x1000 = (uint32_t)cfg->slew_cdeg_per_s * cfg->us_per_10deg;
  const uint32_t q8_per_s = (us_per_s_x1000 / 1000u) * 256u + ((us_per_s_x1000 % 1000u) * 256u) / 1000u;
  uint32_t step;
  if (cfg->slew_cdeg_per_s == 0) return 0;
  step = q8_per_s / (1000000u / FW_SERVO_PERIOD_US);
  return step ? step : 1u;
}

uint32_t fw_servo_step_q8(uint32_t pos_q8, uint16_t target_us, uint32_t max_step_q8) {
  const uint32_t target = (uint32_t)target_us << 8;
  if (max_step_q8 == 0) return target;
  if (pos_q8 < target) return target - pos_q8 > max_step_q8 ? pos_q8 + max_step_q8 : target;
  return pos_q8 - target > max_step_q8 ? pos_q8 - max_step_q8 : target;
}

int fw_config_valid(const pl_config *cfg) {
  return cfg->report_hz >= 1 && cfg->report_hz <= 100 && cfg->status_period_ds >= 1 &&
         cfg->pulse_min_us >= 500 && cfg->pulse_max_us <= 2500 &&
         cfg->pulse_min_us < cfg->pulse_max_us && cfg->pulse_center_us >= cfg->pulse_min_us &&
         cfg->pulse_center_us <= cfg->pulse_max_us && cfg->us_per_10deg >= 10 &&
         cfg->us_per_10deg <= 1000;
}
