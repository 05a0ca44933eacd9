// The standard LDraw colours (LDConfig.ldr, the solid, transparent, metallic and rubber codes
// models use most), embedded so that models without a library get their colours.
#include "ldraw_library.h"

#include <cmath>

namespace unbolt::model::detail {
namespace {

struct StandardColour {
    int code;
    std::uint32_t rgb;  // sRGB, as LDConfig's VALUE
    int alpha;          // LDConfig's ALPHA (255: opaque)
};

// From LDConfig.ldr (LDraw.org, 2023 edition); 16 (main) and 24 (edge) are resolved by the
// importer from the enclosing reference.
constexpr StandardColour kStandardColours[] = {
    {0, 0x1B2A34, 255},   {1, 0x1E5AA8, 255},   {2, 0x00852B, 255},   {3, 0x069D9F, 255},   {4, 0xB40000, 255},
    {5, 0xD3359D, 255},   {6, 0x543324, 255},   {7, 0x8A928D, 255},   {8, 0x545955, 255},   {9, 0x97CBD9, 255},
    {10, 0x58AB41, 255},  {11, 0x00AAA4, 255},  {12, 0xF06D61, 255},  {13, 0xF6A9BB, 255},  {14, 0xFAC80A, 255},
    {15, 0xF4F4F4, 255},  {17, 0xADD9A8, 255},  {18, 0xFFD67F, 255},  {19, 0xD7BA8C, 255},  {20, 0xAFBED6, 255},
    {22, 0x671F81, 255},  {23, 0x0E3E9A, 255},  {25, 0xD67923, 255},  {26, 0x901F76, 255},  {27, 0xA5CA18, 255},
    {28, 0x897D62, 255},  {29, 0xFF9ECD, 255},  {30, 0xA06EB9, 255},  {31, 0xCDA4DE, 255},  {33, 0x0020A0, 128},
    {34, 0x237841, 128},  {35, 0x56E646, 128},  {36, 0xC91A09, 128},  {37, 0xDF6695, 128},  {38, 0xFF800D, 128},
    {39, 0xC1DFF0, 128},  {40, 0x635F52, 128},  {41, 0x559AB7, 128},  {42, 0xC0FF00, 128},  {43, 0xAEE9EF, 128},
    {44, 0x96709F, 128},  {45, 0xFC97AC, 128},  {46, 0xF5CD2F, 128},  {47, 0xFCFCFC, 128},  {52, 0xA5A5CB, 128},
    {54, 0xDAB000, 128},  {57, 0xF08F1C, 128},  {68, 0xFDC383, 255},  {69, 0x8A12A8, 255},  {70, 0x5F3109, 255},
    {71, 0xA0A5A9, 255},  {72, 0x6C6E68, 255},  {73, 0x7396C8, 255},  {74, 0x7FC475, 255},  {77, 0xFECCCF, 255},
    {78, 0xFFC995, 255},  {80, 0x767676, 255},  {82, 0xDBAC34, 255},  {84, 0xAA7D55, 255},  {85, 0x441A91, 255},
    {86, 0x7B5D41, 255},  {89, 0x1C58A7, 255},  {92, 0xBB805A, 255},  {100, 0xF9B7A5, 255}, {110, 0x26469A, 255},
    {112, 0x4861AC, 255}, {115, 0xB7D425, 255}, {118, 0x9CD6CC, 255}, {120, 0xDEEA92, 255}, {125, 0xF9A777, 255},
    {128, 0xAD6140, 255}, {135, 0x9CA3A8, 255}, {137, 0x5677BA, 255}, {142, 0xDCBE61, 255}, {148, 0x575857, 255},
    {150, 0xBBBDBC, 255}, {151, 0xC8C8C8, 255}, {179, 0x898788, 255}, {183, 0xF2F3F2, 255}, {191, 0xFCAC00, 255},
    {212, 0x9DC3F7, 255}, {216, 0x872B17, 255}, {226, 0xFFEC6C, 255}, {232, 0x77C9D8, 255}, {256, 0x212121, 255},
    {272, 0x19325A, 255}, {288, 0x00451A, 255}, {297, 0xAA7F2E, 255}, {308, 0x352100, 255}, {313, 0x54A9C8, 255},
    {320, 0x720012, 255}, {321, 0x1498D7, 255}, {322, 0x3EC2DD, 255}, {323, 0xBDDCD8, 255}, {326, 0xDFEEA5, 255},
    {330, 0x9B9A5A, 255}, {334, 0xDFC176, 255}, {335, 0xD67572, 255}, {351, 0xF785B1, 255}, {353, 0xFF6D77, 255},
    {366, 0xD86D2C, 255}, {373, 0x75657D, 255}, {375, 0xC1C2C1, 255}, {378, 0x708E7C, 255}, {379, 0x70819A, 255},
    {383, 0xCECECE, 255}, {450, 0xD27744, 255}, {462, 0xF58624, 255}, {484, 0x91501C, 255}, {503, 0xBCB4A5, 255},
};

float linear(std::uint32_t channel)
{
    const double c = double(channel) / 255.0;
    return float(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}

std::array<float, 4> fromRgb(std::uint32_t rgb, int alpha)
{
    return {linear((rgb >> 16) & 0xFF), linear((rgb >> 8) & 0xFF), linear(rgb & 0xFF), float(alpha) / 255.0f};
}

}  // namespace

std::optional<std::array<float, 4>> ldrawColour(int code, const LDrawColourDefinitions& definitions)
{
    if (auto defined = definitions.find(code); defined != definitions.end())
        return defined->second;
    if ((code & 0xFF000000) == 0x02000000)  // direct colour 0x2RRGGBB
        return fromRgb(std::uint32_t(code) & 0xFFFFFF, 255);
    for (const StandardColour& c : kStandardColours)
        if (c.code == code)
            return fromRgb(c.rgb, c.alpha);
    return std::nullopt;
}

}  // namespace unbolt::model::detail
