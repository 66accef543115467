// Closed loop with the app registry, outputs, reproducibility, replay determinism.
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "check.hpp"
#include "simulation.hpp"

namespace
{
std::string slurp(const std::string &p)
{
    std::ifstream is(p, std::ios::binary);
    std::stringstream ss;
    ss << is.rdbuf();
    return ss.str();
}

std::string bin(const char *name)
{
    const char *b = std::getenv("TOPSPIN_BUILD");
    return std::string(b ? b : "build") + "/host/bin/" + name;
}

void run_demo(const std::string &out, int seed)
{
    tsim::Simulation s;
    s.scenario().set("fsw.app=demo");
    s.scenario().set("sim.duration_s=20");
    s.scenario().set("sim.seed=" + std::to_string(seed));
    s.scenario().set("sim.sensors_every_frame=1");
    s.scenario().set("sim.output_interval_s=0.1");
    s.configure();
    s.run(out, false);
}
} // namespace

TEST(loop_demo_app_writes_outputs)
{
    run_demo("/tmp/tsim_loop_a", 7);
    std::string fsw = slurp("/tmp/tsim_loop_a/fsw.csv");
    CHECK(fsw.find("t_us,exec.mode,demo.q0") == 0);
    // 20 s at 10 Hz: 201 frames, header + 201 rows
    int rows = 0;
    for (char c : fsw)
        rows += c == '\n';
    CHECK(rows == 202);
    std::string sum = slurp("/tmp/tsim_loop_a/summary.json");
    CHECK(sum.find("\"seed\": 7") != std::string::npos);
    CHECK(sum.find("\"fsw.step_errors\": 0") != std::string::npos);
    // the demo app switches to NOMINAL (mode 1) at t0 + 3 s through its time-tag queue
    // (default epoch 2026-03-20T12:00:00Z = 827280069184000 us TT)
    CHECK(fsw.find("\n827280071184000,0,") != std::string::npos);
    CHECK(fsw.find("\n827280074184000,1,") != std::string::npos);
}

TEST(loop_same_seed_same_outputs)
{
    run_demo("/tmp/tsim_loop_b", 7);
    CHECK(slurp("/tmp/tsim_loop_a/truth.csv") == slurp("/tmp/tsim_loop_b/truth.csv"));
    CHECK(slurp("/tmp/tsim_loop_a/sensors.csv") == slurp("/tmp/tsim_loop_b/sensors.csv"));
    CHECK(slurp("/tmp/tsim_loop_a/fsw.csv") == slurp("/tmp/tsim_loop_b/fsw.csv"));
}

TEST(replay_twice_byte_identical_and_matches_closed_loop)
{
    std::string r = bin("topspin-replay") + " --in /tmp/tsim_loop_a/sensors.csv --out ";
    CHECK(std::system((r + "/tmp/tsim_rep1 >/dev/null").c_str()) == 0);
    CHECK(std::system((r + "/tmp/tsim_rep2 >/dev/null").c_str()) == 0);
    std::string f1 = slurp("/tmp/tsim_rep1/fsw.csv");
    CHECK(!f1.empty());
    CHECK(f1 == slurp("/tmp/tsim_rep2/fsw.csv"));
    CHECK(slurp("/tmp/tsim_rep1/summary.json") == slurp("/tmp/tsim_rep2/summary.json"));
    // open-loop replay of the closed loop's sensor stream reproduces its flight outputs
    CHECK(f1 == slurp("/tmp/tsim_loop_a/fsw.csv"));
}

TEST(replay_rejects_bad_rows)
{
    std::ofstream("/tmp/tsim_bad_sensors.csv") << "t_us,mag.valid,mag.b_body_x_nT\n0,1,abc\n";
    std::string r = bin("topspin-replay") +
                    " --in /tmp/tsim_bad_sensors.csv --out /tmp/tsim_rep3 2>/tmp/tsim_rep3.err";
    CHECK(std::system(r.c_str()) != 0);
    CHECK(slurp("/tmp/tsim_rep3.err").find("tsim_bad_sensors.csv:2: column 'mag.b_body_x_nT'") !=
          std::string::npos);
}

TEST(loop_unknown_app_is_a_config_error)
{
    tsim::Simulation s;
    s.scenario().set("fsw.app=nosuchapp");
    bool threw = false;
    try {
        s.configure();
    } catch (const tsim::ConfigError &e) {
        threw = std::string(e.what()).find("fsw.app: unknown application 'nosuchapp'") == 0;
    }
    CHECK(threw);
}
