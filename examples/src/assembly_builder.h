// Shared scaffolding of the generators: collecting meshes and placed parts, contacts by
// construction, part names, colours, and the parameter values a generator was called with.
#pragma once

#include "unbolt/examples/assembly.h"
#include "unbolt/examples/generators.h"
#include "unbolt/examples/mesh_builder.h"

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace unbolt::examples {

using Colour = std::array<float, 4>;

// A small palette of pleasant linear-RGB colours.
namespace palette {
inline constexpr Colour steel{0.62f, 0.64f, 0.68f, 1.0f};
inline constexpr Colour darkSteel{0.32f, 0.34f, 0.38f, 1.0f};
inline constexpr Colour brass{0.78f, 0.60f, 0.22f, 1.0f};
inline constexpr Colour copper{0.72f, 0.38f, 0.22f, 1.0f};
inline constexpr Colour castIron{0.22f, 0.24f, 0.27f, 1.0f};
inline constexpr Colour blue{0.16f, 0.36f, 0.66f, 1.0f};
inline constexpr Colour red{0.76f, 0.16f, 0.14f, 1.0f};
inline constexpr Colour green{0.20f, 0.56f, 0.30f, 1.0f};
inline constexpr Colour yellow{0.92f, 0.74f, 0.12f, 1.0f};
inline constexpr Colour orange{0.90f, 0.46f, 0.10f, 1.0f};
inline constexpr Colour sand{0.84f, 0.76f, 0.60f, 1.0f};
inline constexpr Colour marble{0.90f, 0.88f, 0.84f, 1.0f};
inline constexpr Colour terracotta{0.70f, 0.36f, 0.26f, 1.0f};
inline constexpr Colour slate{0.40f, 0.44f, 0.50f, 1.0f};
inline constexpr Colour wood{0.58f, 0.40f, 0.24f, 1.0f};
inline constexpr Colour black{0.08f, 0.08f, 0.09f, 1.0f};
}  // namespace palette

// "bolt", 3 -> "bolt.003"
std::string numbered(std::string_view stem, int number);

class AssemblyBuilder {
public:
    explicit AssemblyBuilder(std::string kind);

    int addMesh(Mesh mesh);
    int addPart(std::string name, int mesh, const Pose& pose, const Colour& colour, std::string group = {});
    void addContact(int a, int b);
    Facts& facts() { return m_assembly.facts; }
    const Part& part(int index) const { return m_assembly.parts[std::size_t(index)]; }
    int partCount() const { return int(m_assembly.parts.size()); }

    // Scales every mesh and placement uniformly (facts are computed by finish()).
    void scaleAll(double factor);

    // Sorts the contacts and fills partCount, uniqueMeshCount and the world bounding box.
    Assembly finish();

private:
    Assembly m_assembly;
};

// Parameter values after defaults and validation.
class ResolvedParameters {
public:
    ResolvedParameters(const GeneratorSpec& spec, const Parameters& given);
    double value(std::string_view name) const;
    int integer(std::string_view name) const { return int(value(name)); }

private:
    Parameters m_values;
};

// One generator per kind (generator_<kind>.cpp).
Assembly buildContainer(const ResolvedParameters& p);
Assembly buildPress(const ResolvedParameters& p);
Assembly buildValve(const ResolvedParameters& p);
Assembly buildWall(const ResolvedParameters& p);
Assembly buildStuds(const ResolvedParameters& p);
Assembly buildTower(const ResolvedParameters& p);
Assembly buildEngine(const ResolvedParameters& p);
Assembly buildRadial(const ResolvedParameters& p);
Assembly buildInterlock(const ResolvedParameters& p);

}  // namespace unbolt::examples
