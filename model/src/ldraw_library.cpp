// Reading LDraw files and finding the files they refer to (ldraw_library.h).
#include "ldraw_library.h"

#include "import_support.h"

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QFileInfo>

#include <algorithm>
#include <cmath>

namespace unbolt::model::detail {
namespace {

// The whitespace-separated fields of a line, and where each starts (a type-1 file name is
// the rest of the line and may hold spaces).
struct Fields {
    QList<QByteArrayView> words;
    QList<qsizetype> starts;
};

Fields split(QByteArrayView line)
{
    Fields fields;
    qsizetype i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t'))
            ++i;
        const qsizetype start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t')
            ++i;
        if (i > start) {
            fields.words.push_back(line.sliced(start, i - start));
            fields.starts.push_back(start);
        }
    }
    return fields;
}

bool toDouble(QByteArrayView text, double& x)
{
    bool ok = false;
    x = text.toByteArray().toDouble(&ok);
    return ok && std::isfinite(x);
}

bool toColour(QByteArrayView text, int& colour)
{
    bool ok = false;
    const QByteArray t = text.toByteArray();
    colour = t.startsWith("0x") || t.startsWith("0X") ? t.mid(2).toInt(&ok, 16) : t.toInt(&ok);
    return ok;
}

bool equalWord(QByteArrayView word, const char* text)
{
    return word.compare(QByteArrayView(text), Qt::CaseInsensitive) == 0;
}

// The kind named by an "0 !LDRAW_ORG" (or "0 LDRAW_ORG") header.
std::optional<LDrawKind> headerKind(QByteArrayView type)
{
    const QByteArray t = type.toByteArray().toLower();
    if (t.contains("primitive") || t.contains("subpart"))
        return LDrawKind::Primitive;
    if (t.contains("part") || t.contains("shortcut"))
        return LDrawKind::Part;
    if (t.contains("model"))
        return LDrawKind::Model;
    return std::nullopt;
}

// "0 !COLOUR Name CODE 4 VALUE #C91A09 EDGE #333333 [ALPHA 128] …" → code, linear RGBA.
void readColourDefinition(const Fields& f, LDrawColourDefinitions& colours)
{
    int code = -1;
    QByteArray value;
    int alpha = 255;
    for (qsizetype k = 2; k + 1 < f.words.size(); ++k) {
        if (equalWord(f.words[k], "CODE"))
            code = f.words[k + 1].toByteArray().toInt();
        else if (equalWord(f.words[k], "VALUE"))
            value = f.words[k + 1].toByteArray();
        else if (equalWord(f.words[k], "ALPHA"))
            alpha = f.words[k + 1].toByteArray().toInt();
    }
    if (code < 0 || !value.startsWith('#') || value.size() != 7)
        return;
    bool ok = false;
    const int rgb = value.mid(1).toInt(&ok, 16);
    if (!ok)
        return;
    if (const auto colour = ldrawColour(0x2000000 | rgb, {})) {
        std::array<float, 4> c = *colour;
        c[3] = float(std::clamp(alpha, 0, 255)) / 255.0f;
        colours[code] = c;
    }
}

// One file's lines; `text` holds just that file.
LDrawFile parseFile(const QList<QByteArrayView>& lines, const QString& name, LDrawColourDefinitions& colours)
{
    LDrawFile file;
    file.name = name;
    bool clockwise = false, invertNext = false, seenGeometry = false, seenTitle = false;
    for (QByteArrayView raw : lines) {
        const QByteArrayView line = raw.trimmed();
        if (line.isEmpty())
            continue;
        const Fields f = split(line);
        bool ok = false;
        const int type = f.words[0].toByteArray().toInt(&ok);
        if (!ok) {
            ++file.malformedLines;
            continue;
        }
        if (type == 0) {
            if (f.words.size() < 2)
                continue;
            const QByteArrayView w = f.words[1];
            if (equalWord(w, "STEP") || equalWord(w, "ROTSTEP")) {
                ++file.steps;
            } else if (equalWord(w, "BFC")) {
                for (qsizetype k = 2; k < f.words.size(); ++k) {
                    if (equalWord(f.words[k], "CERTIFY"))
                        file.certified = !seenGeometry;
                    else if (equalWord(f.words[k], "NOCERTIFY"))
                        file.certified = false;
                    else if (equalWord(f.words[k], "CW"))
                        clockwise = true;
                    else if (equalWord(f.words[k], "CCW"))
                        clockwise = false;
                    else if (equalWord(f.words[k], "INVERTNEXT"))
                        invertNext = true;
                }
            } else if ((equalWord(w, "!LDRAW_ORG") || equalWord(w, "LDRAW_ORG")) && f.words.size() > 2) {
                if (const auto kind = headerKind(f.words[2])) {
                    file.kind = *kind;
                    file.hasHeader = true;
                }
            } else if (equalWord(w, "!COLOUR")) {
                readColourDefinition(f, colours);
            } else if (!seenTitle && !w.startsWith('!') && !equalWord(w, "Name:") && !equalWord(w, "Author:") &&
                       !equalWord(w, "FILE")) {
                file.description = QString::fromUtf8(line.sliced(f.starts[1]).toByteArray()).trimmed();
            }
            seenTitle = true;
            continue;
        }
        seenTitle = true;
        LDrawLine out;
        out.type = type;
        out.step = file.steps;
        if (type == 1) {
            double v[12];
            bool good = f.words.size() >= 15 && toColour(f.words[1], out.colour);
            for (int k = 0; good && k < 12; ++k)
                good = toDouble(f.words[2 + k], v[k]);
            if (!good) {
                ++file.malformedLines;
                invertNext = false;
                continue;
            }
            out.matrix << v[3], v[4], v[5], v[0], v[6], v[7], v[8], v[1], v[9], v[10], v[11], v[2], 0, 0, 0, 1;
            out.file = QString::fromUtf8(line.sliced(f.starts[14]).toByteArray()).trimmed();
            out.invert = invertNext;
            invertNext = false;
        } else if (type == 3 || type == 4) {
            const qsizetype count = type;
            bool good = f.words.size() >= 2 + 3 * count && toColour(f.words[1], out.colour);
            for (qsizetype k = 0; good && k < count; ++k)
                for (int c = 0; good && c < 3; ++c)
                    good = toDouble(f.words[2 + 3 * k + c], out.points[std::size_t(k)][c]);
            if (!good) {
                ++file.malformedLines;
                continue;
            }
            out.clockwise = clockwise;
        } else if (type == 2 || type == 5) {
            continue;  // edges and optional (conditional) lines: drawing only
        } else {
            ++file.malformedLines;
            continue;
        }
        seenGeometry = true;
        file.lines.push_back(std::move(out));
    }
    return file;
}

}  // namespace

QString normalizedLDrawName(const QString& name)
{
    QString n = name.trimmed().toLower();
    n.replace(QLatin1Char('\\'), QLatin1Char('/'));
    return n;
}

LDrawLibrary::LDrawLibrary(const QString& modelPath, const QString& libraryFolder)
{
    QFile in(modelPath);
    if (!in.open(QIODevice::ReadOnly))
        throw ImportError(importTr("%1: cannot open the file (%2)").arg(modelPath, in.errorString()).toStdString());
    const QByteArray text = in.readAll();
    // The files beside the model, then the library's folders (parts/s/ names start "s/").
    const QFileInfo model(modelPath);
    struct Root {
        QString folder;
        std::optional<LDrawKind> kind;
    };
    std::vector<Root> roots{{model.absolutePath(), std::nullopt}};
    if (!libraryFolder.isEmpty()) {
        const QDir library(libraryFolder);
        for (const QString& prefix : {QString(), QStringLiteral("unofficial/")}) {
            roots.push_back({library.filePath(prefix + QStringLiteral("parts")), LDrawKind::Part});
            roots.push_back({library.filePath(prefix + QStringLiteral("p")), LDrawKind::Primitive});
            roots.push_back({library.filePath(prefix + QStringLiteral("models")), LDrawKind::Model});
        }
    }
    for (const Root& root : roots) {
        const QDir dir(root.folder);
        if (!dir.exists())
            continue;
        // The model's own folder only at its top level: a whole disk must not be indexed.
        const auto flags = root.kind ? QDirIterator::Subdirectories : QDirIterator::NoIteratorFlags;
        for (QDirIterator it(root.folder, QDir::Files, flags); it.hasNext();) {
            const QString file = it.next();
            const QString key = normalizedLDrawName(dir.relativeFilePath(file));
            std::optional<LDrawKind> kind = root.kind;
            if (kind == LDrawKind::Part && key.startsWith(QLatin1String("s/")))
                kind = LDrawKind::Primitive;
            if (!m_folderIndex.contains(key))
                m_folderIndex.insert(key, {file, kind.value_or(LDrawKind::Model)});
        }
    }
    parseText(text, model.fileName(), std::nullopt);
    if (!m_main)
        throw ImportError(importTr("%1: the file holds no LDraw model").arg(modelPath).toStdString());
    m_main->kind = LDrawKind::Model;
}

void LDrawLibrary::parseText(const QByteArray& text, const QString& fallbackName, std::optional<LDrawKind> folderKind)
{
    QList<QByteArrayView> lines;
    for (qsizetype start = 0; start < text.size();) {
        qsizetype end = text.indexOf('\n', start);
        if (end < 0)
            end = text.size();
        lines.push_back(QByteArrayView(text).sliced(start, end - start));
        start = end + 1;
    }
    // Splits the text into its 0 FILE sections (one section without FILE lines).
    QString name = fallbackName;
    bool named = false;     // the section began with 0 FILE
    bool skipping = false;  // inside 0 !DATA (embedded images): not LDraw lines
    QList<QByteArrayView> section;
    auto finish = [&] {
        if ((named || !section.isEmpty()) && !name.isEmpty()) {
            auto file = std::make_shared<LDrawFile>(parseFile(section, name, m_colours));
            if (!file->hasHeader) {
                // No !LDRAW_ORG line: the library folder decides, else a .dat file with faces is a part.
                const bool faces =
                    std::any_of(file->lines.begin(), file->lines.end(), [](const LDrawLine& l) { return l.type != 1; });
                file->kind = folderKind                                                           ? *folderKind
                             : name.endsWith(QLatin1String(".dat"), Qt::CaseInsensitive) && faces ? LDrawKind::Part
                                                                                                  : LDrawKind::Model;
            }
            if (!m_main && (named || !file->lines.empty()))  // not just a comment header before 0 FILE
                m_main = file;
            const QString key = normalizedLDrawName(name);
            if (!m_files.contains(key))
                m_files.insert(key, file);
        }
        section.clear();
        name.clear();
        named = false;
    };
    for (QByteArrayView raw : lines) {
        const QByteArrayView line = raw.trimmed();
        const bool fileLine = line.startsWith("0 FILE ");
        if (fileLine || line.startsWith("0 !DATA ") || line == "0 NOFILE") {
            if (!skipping)
                finish();
            skipping = line.startsWith("0 !DATA ");
            if (fileLine) {
                name = QString::fromUtf8(line.sliced(7).toByteArray()).trimmed();
                named = true;
            }
            continue;
        }
        if (!skipping)
            section.push_back(line);
    }
    if (!skipping)
        finish();
}

const LDrawFile* LDrawLibrary::find(const QString& reference)
{
    const QString key = normalizedLDrawName(reference);
    if (auto known = m_files.find(key); known != m_files.end())
        return known->get();
    std::shared_ptr<LDrawFile> found;
    for (const QString& candidate : {key, QStringLiteral("s/") + key, QStringLiteral("48/") + key}) {
        const auto indexed = m_folderIndex.find(candidate);
        if (indexed == m_folderIndex.end())
            continue;
        QFile in(indexed->first);
        if (!in.open(QIODevice::ReadOnly))
            continue;
        const qsizetype before = m_files.size();
        parseText(in.readAll(), reference, indexed->second);
        if (m_files.size() > before)
            found = m_files.value(key);
        break;
    }
    m_files.insert(key, found);
    return found.get();
}

}  // namespace unbolt::model::detail
