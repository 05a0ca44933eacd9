// LDraw files as the importer reads them (ldraw_import.cpp): the model's own embedded files
// (0 FILE … 0 NOFILE), then the files beside the model, then an LDraw library folder (parts/,
// p/, models/ and their unofficial/ twins). Names are compared without case, \ and / alike.
#pragma once

#include <Eigen/Core>
#include <QHash>
#include <QString>
#include <QStringList>

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <vector>

namespace unbolt::model::detail {

// What a referenced file is: a model or sub-model (an assembly level), a part (one rigid part
// of the assembly), or a primitive or sub-part (geometry inside a part).
enum class LDrawKind { Model, Part, Primitive };

struct LDrawLine {
    int type = 0;  // 1, 3 or 4 (edge and optional lines carry no geometry and are not kept)
    int colour = 16;
    Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();  // type 1
    QString file;                                          // type 1: the reference as written
    std::array<Eigen::Vector3d, 4> points;                 // types 3 and 4
    bool invert = false;                                   // type 1 after 0 BFC INVERTNEXT
    bool clockwise = false;                                // types 3 and 4: the winding in force (0 BFC CW)
    int step = 0;                                          // how many 0 STEP lines of the file came before
};

struct LDrawFile {
    QString name;         // as the file calls itself (0 FILE, or the file name)
    QString description;  // the first comment line ("Brick 2 x 2")
    LDrawKind kind = LDrawKind::Model;
    bool hasHeader = false;  // the kind came from an !LDRAW_ORG line
    bool certified = false;  // 0 BFC CERTIFY: the windings are meaningful
    int steps = 0;           // 0 STEP lines
    std::vector<LDrawLine> lines;
    int malformedLines = 0;
};

// The colour definitions (0 !COLOUR) a file brings: code → linear RGBA.
using LDrawColourDefinitions = std::map<int, std::array<float, 4>>;

class LDrawLibrary {
public:
    // Reads `modelPath` (throws ImportError when it cannot be read) and indexes `libraryFolder`
    // (empty: none).
    LDrawLibrary(const QString& modelPath, const QString& libraryFolder);

    // The model's first file: the main model.
    const LDrawFile& mainModel() const { return *m_main; }
    // The file a type-1 line refers to; nullptr when it is nowhere to be found.
    const LDrawFile* find(const QString& reference);
    const LDrawColourDefinitions& colourDefinitions() const { return m_colours; }

private:
    // Adds the 0 FILE sections of `text` (one file without them, called `fallbackName`);
    // `folderKind` is the library folder's kind for files without an !LDRAW_ORG header.
    void parseText(const QByteArray& text, const QString& fallbackName, std::optional<LDrawKind> folderKind);

    std::shared_ptr<LDrawFile> m_main;
    QHash<QString, std::shared_ptr<LDrawFile>> m_files;           // by normalized name; null: known missing
    QHash<QString, std::pair<QString, LDrawKind>> m_folderIndex;  // normalized name → path, folder kind
    LDrawColourDefinitions m_colours;
};

// A reference's name as the library compares it: lower case, forward slashes, trimmed.
QString normalizedLDrawName(const QString& name);

// The LDConfig colour of `code` (16 and 24 resolved by the caller), nullopt for unknown codes;
// direct colours 0x2RRGGBB included.
std::optional<std::array<float, 4>> ldrawColour(int code, const LDrawColourDefinitions& definitions);

}  // namespace unbolt::model::detail
