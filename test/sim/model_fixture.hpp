// One model of the registry configured from --set style assignments, for the model tests.
#ifndef TSIM_TEST_MODEL_FIXTURE_HPP
#define TSIM_TEST_MODEL_FIXTURE_HPP

#include <cstring>
#include <initializer_list>
#include <stdexcept>
#include <string>

#include "simulation.hpp"

namespace tsim
{

struct ModelFixture {
    Simulation sim; // declares every key
    std::vector<std::unique_ptr<SimModel>> models = make_models();
    Spacecraft sc;
    // Apply the assignments, configure the model called name; throws when it is unknown or
    // stays inactive with these settings.
    SimModel *get(const char *name, std::initializer_list<const char *> sets)
    {
        for (const char *s : sets)
            sim.scenario().set(s);
        for (auto &m : models)
            if (std::strcmp(m->name(), name) == 0) {
                if (!m->configure(sim.scenario(), sc))
                    throw std::runtime_error(std::string("model inactive: ") + name);
                return m.get();
            }
        throw std::runtime_error(std::string("no model ") + name);
    }
};

} // namespace tsim

#endif
