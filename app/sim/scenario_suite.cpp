#include "app/sim/scenario_suite.hpp"

#include "app/sim/compare.hpp"

namespace ns::sim {

SuiteResult runSuite(const SuiteOptions& o) {
    CompareOptions c;
    for (const char* name : {"paper", "nanoswarm", "euler-pid"}) {
        c.controllers.push_back(parseControllerChoice(name));
    }
    c.seeds = o.seeds;
    c.assignments = o.assignments;
    c.scenarios = o.scenarios;
    const CompareResult r = runCompare(c);
    SuiteResult res;
    res.runs = r.runs;
    res.markdown = r.markdown;
    res.json = r.json;
    return res;
}

}  // namespace ns::sim
