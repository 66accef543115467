// sensors.csv: one row per frame, every field of ts_sensors_t (documented in docs/sim.md s5).
// An empty cell means "not sampled": on reading, the group's valid flag is false.
#ifndef TSIM_SENSORS_CSV_HPP
#define TSIM_SENSORS_CSV_HPP

#include <cstdio>
#include <string>
#include <vector>

#include "core.hpp"

namespace tsim
{

std::string sensors_csv_header();                                      // "t_us,sun2.valid,..."
std::string sensors_csv_row(ts_time_us_t t_us, const ts_sensors_t &s); // no newline
// Parse a data row against a header (columns may come in any order; unknown columns are an
// error; absent or empty cells leave the field zero/invalid). Throws ConfigError.
void sensors_csv_parse(const std::vector<std::string> &header, const std::string &row,
                       ts_time_us_t &t_us, ts_sensors_t &s, const std::string &where);
std::vector<std::string> csv_split(const std::string &line);

// fsw.csv: t_us, every telemetry field of the application, then the actuator commands.
void fsw_csv_header(FILE *f, const std::vector<ts_tm_field_t> &fields);
void fsw_csv_row(FILE *f, ts_time_us_t t_us, const std::vector<ts_tm_field_t> &fields,
                 const ts_actuators_t &act);

} // namespace tsim

#endif
