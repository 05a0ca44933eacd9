// unbolt-bench recurrences: the time findRecurrences takes from one selection (paper §4.3: the
// search should feel instant on the 4,193-part tower), the instances it finds against the
// generator's documented repeats, and the time of a split stack. Contacts are computed from
// the geometry (timed apart), or with --documented taken from the generator's facts.
#include "bench_table.h"

#include "unbolt/examples/generators.h"
#include "unbolt/model/blocking_scene.h"
#include "unbolt/model/example_assembly.h"
#include "unbolt/model/recurrences.h"
#include "unbolt/model/split_stack.h"

#include <algorithm>
#include <cstdio>
#include <string>

namespace unbolt::bench {
namespace {

struct RecurrenceCase {
    std::string label;
    std::string kind;
    examples::Parameters parameters;
    std::size_t group;  // the recurringGroups entry selected
};

std::vector<RecurrenceCase> cases()
{
    return {{"tower 4,193: lamp", "tower", {}, 959},
            {"tower 4,193: column", "tower", {}, 0},
            {"tower 4,193: arch", "tower", {}, 32},
            {"studs 501: brick pair", "studs", {}, 0},
            {"radial 9 cylinders: unit", "radial", {}, 0}};
}

// Repeats of the selected group's mesh sequence among the generator's documented repeats.
std::size_t documentedRepeats(const examples::Assembly& example, const std::vector<int>& first)
{
    const auto meshes = [&](const std::vector<int>& group) {
        std::vector<int> list;
        for (int p : group)
            list.push_back(example.parts[std::size_t(p)].mesh);
        return list;
    };
    return std::size_t(std::count_if(example.facts.recurringGroups.begin(), example.facts.recurringGroups.end(),
                                     [&](const std::vector<int>& g) { return meshes(g) == meshes(first); }));
}

int runRecurrences(const std::vector<std::string>& arguments)
{
    const bool documented = std::find(arguments.begin(), arguments.end(), "--documented") != arguments.end();
    Table table(
        {"selection", "parts", "selected", "contacts", "instances", "documented", "find (best of 20)", "split stack"});
    std::string loadedKind;
    examples::Assembly example;
    model::Assembly assembly;
    gpu::ContactGraph contacts;
    double contactSeconds = 0;
    for (const RecurrenceCase& c : cases()) {
        if (c.kind != loadedKind) {
            example = examples::generate(c.kind, c.parameters);
            assembly = model::assemblyFromExample(example);
            Stopwatch watch;
            contacts = documented ? model::documentedContacts(example) : model::contactGraph(assembly);
            contactSeconds = watch.seconds();
            loadedKind = c.kind;
        }
        const std::vector<int>& group = example.facts.recurringGroups.at(c.group);
        const std::vector<std::uint32_t> selection(group.begin(), group.end());
        double best = 1e30;
        std::size_t found = 0;
        for (int run = 0; run < 20; ++run) {
            Stopwatch watch;
            found = model::findRecurrences(assembly, contacts, selection).instances.size();
            best = std::min(best, watch.seconds());
        }
        // Split stack through the first and last of the group's instances along the stack.
        std::string split = "-";
        if (c.kind == "tower" && c.group == 0) {
            std::vector<std::uint32_t> separators;
            for (std::uint32_t p = 0; p < example.parts.size(); ++p)
                if (example.parts[p].name.starts_with("floor.L3.") || example.parts[p].name.starts_with("floor.L7."))
                    separators.push_back(p);
            Stopwatch watch;
            const model::SplitStack stack = model::splitStack(assembly, contacts, separators);
            split =
                formatSeconds(watch.seconds()) + " (" + std::to_string(stack.partitions({}).size()) + " partitions)";
        }
        table.addRow({c.label, std::to_string(assembly.parts.size()), std::to_string(selection.size()),
                      (documented ? "documented " : "computed ") + formatSeconds(contactSeconds), std::to_string(found),
                      std::to_string(documentedRepeats(example, group)), formatSeconds(best), split});
    }
    std::printf("%s", table.toString().c_str());
    return 0;
}

const bool registered = [] {
    benchmarks().push_back(
        {"recurrences", "[--documented]  findRecurrences and split stack on tower, studs, radial", &runRecurrences});
    return true;
}();

}  // namespace
}  // namespace unbolt::bench
