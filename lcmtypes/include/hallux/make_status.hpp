#pragma once
// One STATUS message as every hallux process sends it (plant, planner,
// controller), so the fields are filled the same way everywhere.

#include <cstdint>
#include <string>

#include "hallux/status_t.hpp"

namespace hallux {

inline status_t make_status(int64_t run_id, int64_t tick, int64_t utime, const std::string& process, int8_t level,
                            const std::string& code, const std::string& message, double solve_time_us = 0.0,
                            int32_t deadline_misses = 0) {
  status_t s;
  s.run_id = run_id;
  s.utime = utime;
  s.tick = tick;
  s.process = process;
  s.level = level;
  s.code = code;
  s.message = message;
  s.solve_time_us = solve_time_us;
  s.deadline_misses = deadline_misses;
  return s;
}

}  // namespace hallux
