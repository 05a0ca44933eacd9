// unbolt-cli info, generate, preprocess, blockers, stats, plan, recurrences, split-stack and export:
// output, JSON, exit status and one-line errors.
#include "cli_process.h"
#include "test_files.h"
#include "test_meshes.h"

#include "unbolt/model/assembly_import.h"
#include "unbolt/model/project_file.h"
#include "unbolt/model/web_manual.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <set>

namespace {

using unbolt::test::cli;
using unbolt::test::CliRun;

TEST(Cli, InfoJsonDescribesAnInstancedFile)
{
    QTemporaryDir dir;
    unbolt::model::test::GltfBuilder gltf;
    const int cube = gltf.addMesh(unbolt::gpu::test::box({0, 0, 0}, {1, 1, 1}));
    gltf.addNode(QStringLiteral("a"), cube);
    gltf.addNode(QStringLiteral("b"), cube, -1, {{QStringLiteral("translation"), QJsonArray{3, 0, 0}}});
    const QString path = dir.filePath(QStringLiteral("two.gltf"));
    gltf.write(path);
    const CliRun run = cli({QStringLiteral("info"), path, QStringLiteral("--json")});
    ASSERT_EQ(run.status, 0) << run.err.toStdString();
    const QJsonObject info = QJsonDocument::fromJson(run.out.toUtf8()).object();
    EXPECT_EQ(info[QStringLiteral("parts")].toInt(), 2);
    EXPECT_EQ(info[QStringLiteral("unique_geometries")].toInt(), 1);
    EXPECT_EQ(info[QStringLiteral("placed_triangles")].toInt(), 24);
    EXPECT_EQ(info[QStringLiteral("units")].toString(), QStringLiteral("m"));
    EXPECT_EQ(info[QStringLiteral("bbox_max")].toArray()[0].toDouble(), 4.0);
    EXPECT_EQ(info[QStringLiteral("open_parts")].toInt(), 0);

    const CliRun text = cli({QStringLiteral("info"), path});
    EXPECT_EQ(text.status, 0);
    EXPECT_TRUE(text.out.contains(QStringLiteral("Parts:             2")));
}

TEST(Cli, BadInputExitsWithTwoAndOneLine)
{
    QTemporaryDir dir;
    const QString garbage = dir.filePath(QStringLiteral("broken.glb"));
    QFile file(garbage);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write("glTF\x02\0\0\0garbage", 16);
    file.close();
    for (const QStringList& arguments : {QStringList{QStringLiteral("info"), QStringLiteral("/no/such/file.glb")},
                                         QStringList{QStringLiteral("info"), garbage},
                                         QStringList{QStringLiteral("info")}, QStringList{QStringLiteral("frobnicate")},
                                         QStringList{QStringLiteral("generate"), QStringLiteral("no-such-kind"),
                                                     QStringLiteral("-o"), dir.filePath(QStringLiteral("x.glb"))},
                                         QStringList{QStringLiteral("generate"), QStringLiteral("container")}}) {
        const CliRun run = cli(arguments);
        EXPECT_EQ(run.status, 2) << arguments.join(QLatin1Char(' ')).toStdString();
        EXPECT_EQ(run.err.trimmed().count(QLatin1Char('\n')), 0) << run.err.toStdString();
        EXPECT_TRUE(run.err.startsWith(QStringLiteral("unbolt-cli: "))) << run.err.toStdString();
    }
}

TEST(Cli, GenerateWritesAnImportableGlb)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("container.glb"));
    const CliRun run = cli({QStringLiteral("generate"), QStringLiteral("container"), QStringLiteral("-o"), path});
    ASSERT_EQ(run.status, 0) << run.err.toStdString();
    const CliRun info = cli({QStringLiteral("info"), path, QStringLiteral("--json")});
    ASSERT_EQ(info.status, 0) << info.err.toStdString();
    const QJsonObject object = QJsonDocument::fromJson(info.out.toUtf8()).object();
    EXPECT_GE(object[QStringLiteral("parts")].toInt(), 3);
    EXPECT_EQ(object[QStringLiteral("open_parts")].toInt(), 0);

    const CliRun list = cli({QStringLiteral("generate"), QStringLiteral("--list")});
    EXPECT_EQ(list.status, 0);
    for (const char* kind : {"container", "press", "valve", "wall", "studs", "tower", "engine", "radial", "interlock"})
        EXPECT_TRUE(list.out.contains(QLatin1String(kind))) << kind;
}

}  // namespace

namespace {

TEST(Cli, PreprocessBlockersAndStatsOnTheContainer)
{
    QTemporaryDir dir;
    const QString model = dir.filePath(QStringLiteral("container.glb"));
    const QString project = dir.filePath(QStringLiteral("container.unbolt"));
    ASSERT_EQ(cli({QStringLiteral("generate"), QStringLiteral("container"), QStringLiteral("-o"), model}).status, 0);
    const CliRun pre =
        cli({QStringLiteral("preprocess"), model, QStringLiteral("-o"), project, QStringLiteral("--backend"),
             QStringLiteral("cpu"), QStringLiteral("--broad"), QStringLiteral("21")});
    ASSERT_EQ(pre.status, 0) << pre.err.toStdString();
    EXPECT_TRUE(QFileInfo::exists(project));

    // The inner block (the last part) is blocked upward by the lid, globally.
    const QJsonObject info =
        QJsonDocument::fromJson(cli({QStringLiteral("info"), model, QStringLiteral("--json")}).out.toUtf8()).object();
    const int inner = info[QStringLiteral("parts")].toInt() - 1;
    const CliRun up = cli({QStringLiteral("blockers"), project, QStringLiteral("--part"), QString::number(inner),
                           QStringLiteral("--direction"), QStringLiteral("0,1,0"), QStringLiteral("--json")});
    ASSERT_EQ(up.status, 0) << up.err.toStdString();
    const QJsonObject result = QJsonDocument::fromJson(up.out.toUtf8()).object();
    EXPECT_FALSE(result[QStringLiteral("free")].toBool());
    EXPECT_EQ(result[QStringLiteral("sample")].toObject()[QStringLiteral("kind")].toString(), QStringLiteral("broad"));
    const QJsonArray blockers = result[QStringLiteral("blockers")].toArray();
    ASSERT_EQ(blockers.size(), 1);
    EXPECT_EQ(blockers[0].toObject()[QStringLiteral("name")].toString(), QStringLiteral("lid"));
    const QJsonArray used = result[QStringLiteral("direction")].toArray();
    EXPECT_NEAR(used[1].toDouble(), 1.0, 0.01);

    // A model instead of a project is preprocessed on the fly and answers the same.
    const CliRun onTheFly =
        cli({QStringLiteral("blockers"), model, QStringLiteral("--part"), QString::number(inner),
             QStringLiteral("--direction"), QStringLiteral("0,1,0"), QStringLiteral("--json"),
             QStringLiteral("--broad"), QStringLiteral("21"), QStringLiteral("--backend"), QStringLiteral("cpu")});
    ASSERT_EQ(onTheFly.status, 0) << onTheFly.err.toStdString();
    EXPECT_EQ(QJsonDocument::fromJson(onTheFly.out.toUtf8()).object()[QStringLiteral("blockers")].toArray(), blockers);

    const CliRun stats = cli({QStringLiteral("stats"), project});
    ASSERT_EQ(stats.status, 0) << stats.err.toStdString();
    for (const char* field : {"Catalog entries:", "C-space exhaustion:", "Primitives before:", "Primitives after:",
                              "T_prep:", "Global:", "Dual:", "Interaction:", "T_plan:"})
        EXPECT_TRUE(stats.out.contains(QLatin1String(field))) << field;
    // Table 1's "Global": the container's inner block is locally free but held by the lid.
    EXPECT_TRUE(stats.out.contains(QRegularExpression(QStringLiteral("Global:\\s+1 parts"))))
        << stats.out.toStdString();

    // plan --save keeps the sequence in the project (saved in place: the store is not rewritten).
    const CliRun plan = cli({QStringLiteral("plan"), project, QStringLiteral("--targets"), QString::number(inner),
                             QStringLiteral("--save")});
    ASSERT_EQ(plan.status, 0) << plan.err.toStdString();
    const CliRun again = cli({QStringLiteral("plan"), project, QStringLiteral("--targets"), QString::number(inner)});
    ASSERT_EQ(again.status, 0) << again.err.toStdString();
    EXPECT_EQ(again.out.section(QStringLiteral("T_plan"), 0, 0), plan.out.section(QStringLiteral("T_plan"), 0, 0));
    EXPECT_EQ(cli({QStringLiteral("plan"), model, QStringLiteral("--save")}).status, 2);

    // Bad input: a part out of range, a broken project, bad option values.
    EXPECT_EQ(cli({QStringLiteral("blockers"), project, QStringLiteral("--part"), QStringLiteral("99"),
                   QStringLiteral("--direction"), QStringLiteral("0,1,0")})
                  .status,
              2);
    const QString broken = dir.filePath(QStringLiteral("broken.unbolt"));
    QFile file(broken);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write("SQLite format 3\0 and then nothing useful", 40);
    file.close();
    EXPECT_EQ(cli({QStringLiteral("stats"), broken}).status, 2);
    EXPECT_EQ(cli({QStringLiteral("preprocess"), model, QStringLiteral("-o"), project, QStringLiteral("--broad"),
                   QStringLiteral("zero")})
                  .status,
              2);
}

// plan on two interlocked links: the note that they never separate is printed and is in the
// JSON, naming the links by name, with the pair as part indices.
TEST(Cli, PlanPrintsAndWritesTheNotes)
{
    QTemporaryDir dir;
    const QString model = dir.filePath(QStringLiteral("interlock.glb"));
    const QString json = dir.filePath(QStringLiteral("sequence.json"));
    ASSERT_EQ(cli({QStringLiteral("generate"), QStringLiteral("interlock"), QStringLiteral("-o"), model}).status, 0);
    const CliRun plan = cli({QStringLiteral("plan"), model, QStringLiteral("--backend"), QStringLiteral("cpu"),
                             QStringLiteral("--json"), json});
    ASSERT_EQ(plan.status, 3) << plan.err.toStdString();  // the links are stuck
    const QRegularExpression printed(QStringLiteral("^Note: 1 pair.*cannot be separated.*: link\\.001 – link\\.002$"),
                                     QRegularExpression::MultilineOption);
    EXPECT_TRUE(plan.out.contains(printed)) << plan.out.toStdString();

    QFile file(json);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QJsonArray notes = QJsonDocument::fromJson(file.readAll()).object()[QStringLiteral("notes")].toArray();
    ASSERT_EQ(notes.size(), 1);
    const QJsonObject note = notes[0].toObject();
    EXPECT_EQ(note[QStringLiteral("kind")].toString(), QStringLiteral("inseparable-pairs"));
    EXPECT_TRUE(note[QStringLiteral("text")].toString().endsWith(QStringLiteral("link.001 – link.002")))
        << note[QStringLiteral("text")].toString().toStdString();
    EXPECT_EQ(note[QStringLiteral("parts")].toArray(), (QJsonArray{0, 1}));
    EXPECT_EQ(note[QStringLiteral("pairs")].toArray(), (QJsonArray{QJsonArray{QJsonArray{0}, QJsonArray{1}}}));
}

// The index of the part named `name` in the imported file (the CLI's numbering).
QString indexOf(const unbolt::model::Assembly& assembly, const QString& name)
{
    for (std::size_t p = 0; p < assembly.parts.size(); ++p)
        if (assembly.parts[p].name == name)
            return QString::number(p);
    ADD_FAILURE() << "no part named " << name.toStdString();
    return {};
}

TEST(Cli, RecurrencesFindsEveryLampAndAppliesTheFuses)
{
    QTemporaryDir dir;
    const QString model = dir.filePath(QStringLiteral("tower.glb"));
    ASSERT_EQ(cli({QStringLiteral("generate"), QStringLiteral("tower"), QStringLiteral("--levels"), QStringLiteral("2"),
                   QStringLiteral("--bays"), QStringLiteral("8"), QStringLiteral("-o"), model})
                  .status,
              0);
    const unbolt::model::Assembly assembly = unbolt::model::importAssembly(model);
    const QString lamp = indexOf(assembly, QStringLiteral("lamp.bracket.L1.0")) + QLatin1Char(',') +
                         indexOf(assembly, QStringLiteral("lamp.ring.L1.0"));
    const CliRun run = cli({QStringLiteral("recurrences"), model, QStringLiteral("--parts"), lamp,
                            QStringLiteral("--json"), QStringLiteral("-")});
    ASSERT_EQ(run.status, 0) << run.err.toStdString();
    const QJsonObject json = QJsonDocument::fromJson(run.out.toUtf8()).object();
    EXPECT_EQ(json[QStringLiteral("format")].toString(), QStringLiteral("unbolt-recurrences"));
    EXPECT_EQ(json[QStringLiteral("count")].toInt(), 16);  // a lamp per bay on each of the two upper floors
    const QJsonArray instances = json[QStringLiteral("instances")].toArray();
    ASSERT_EQ(instances.size(), 16);
    QStringList first;
    for (const QJsonValue& p : instances[0].toObject()[QStringLiteral("parts")].toArray())
        first << QString::number(p.toInt());
    EXPECT_EQ(first.join(QLatin1Char(',')), lamp);
    for (const QJsonValue& instance : instances) {
        const QJsonArray parts = instance.toObject()[QStringLiteral("parts")].toArray();
        ASSERT_EQ(parts.size(), 2);
        EXPECT_TRUE(assembly.parts[std::size_t(parts[0].toInt())].name.startsWith(QStringLiteral("lamp.bracket.")));
        EXPECT_TRUE(assembly.parts[std::size_t(parts[1].toInt())].name.startsWith(QStringLiteral("lamp.ring.")));
    }

    const CliRun text = cli({QStringLiteral("recurrences"), model, QStringLiteral("--parts"), lamp});
    ASSERT_EQ(text.status, 0) << text.err.toStdString();
    EXPECT_TRUE(text.out.startsWith(QStringLiteral("16 instances"))) << text.out.toStdString();

    // --apply fuses every instance into the project it writes.
    const QString project = dir.filePath(QStringLiteral("lamps.unbolt"));
    const CliRun apply = cli({QStringLiteral("recurrences"), model, QStringLiteral("--parts"), lamp,
                              QStringLiteral("--apply"), QStringLiteral("-o"), project});
    ASSERT_EQ(apply.status, 0) << apply.err.toStdString();
    EXPECT_EQ(unbolt::model::readProjectFile(project).partitions.size(), 16u);

    // Bad input: no parts, parts that do not touch, --apply without an output.
    const QString apart = indexOf(assembly, QStringLiteral("lamp.bracket.L1.0")) + QStringLiteral(",") +
                          indexOf(assembly, QStringLiteral("ground"));
    for (const QStringList& arguments :
         {QStringList{QStringLiteral("recurrences"), model},
          QStringList{QStringLiteral("recurrences"), model, QStringLiteral("--parts"), apart},
          QStringList{QStringLiteral("recurrences"), model, QStringLiteral("--parts"), QStringLiteral("x")},
          QStringList{QStringLiteral("recurrences"), model, QStringLiteral("--parts"), lamp, QStringLiteral("--apply")},
          QStringList{QStringLiteral("recurrences"), QStringLiteral("/no/such/file.glb"), QStringLiteral("--parts"),
                      lamp}}) {
        const CliRun bad = cli(arguments);
        EXPECT_EQ(bad.status, 2) << arguments.join(QLatin1Char(' ')).toStdString();
        EXPECT_EQ(bad.err.trimmed().count(QLatin1Char('\n')), 0) << bad.err.toStdString();
    }
}

TEST(Cli, SplitStackPrintsThePartitions)
{
    QTemporaryDir dir;
    const QString model = dir.filePath(QStringLiteral("studs.glb"));
    ASSERT_EQ(cli({QStringLiteral("generate"), QStringLiteral("studs"), QStringLiteral("--columns"),
                   QStringLiteral("1"), QStringLiteral("--rows"), QStringLiteral("1"), QStringLiteral("--layers"),
                   QStringLiteral("8"), QStringLiteral("-o"), model})
                  .status,
              0);
    const unbolt::model::Assembly assembly = unbolt::model::importAssembly(model);
    const auto brick = [&](int l) { return indexOf(assembly, QStringLiteral("brick.L%1.c0.r0").arg(l)); };
    const QString jsonPath = dir.filePath(QStringLiteral("split.json"));
    const CliRun run = cli({QStringLiteral("split-stack"), model, QStringLiteral("--separators"),
                            brick(2) + QLatin1Char(',') + brick(5), QStringLiteral("--json"), jsonPath});
    ASSERT_EQ(run.status, 0) << run.err.toStdString();
    EXPECT_TRUE(run.out.contains(QStringLiteral("3 partitions"))) << run.out.toStdString();
    QFile file(jsonPath);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QJsonObject json = QJsonDocument::fromJson(file.readAll()).object();
    EXPECT_EQ(json[QStringLiteral("format")].toString(), QStringLiteral("unbolt-split-stack"));
    const QJsonArray partitions = json[QStringLiteral("partitions")].toArray();
    ASSERT_EQ(partitions.size(), 3);
    // Below: the base plate and layers 0 and 1; between: layers 3 and 4; above: 6 and 7.
    const auto names = [&](const QJsonValue& partition) {
        QStringList list;
        for (const QJsonValue& p : partition.toObject()[QStringLiteral("parts")].toArray())
            list << assembly.parts[std::size_t(p.toInt())].name;
        list.sort();
        return list.join(QLatin1Char(' '));
    };
    EXPECT_EQ(names(partitions[0]), QStringLiteral("base plate brick.L0.c0.r0 brick.L1.c0.r0"));
    EXPECT_EQ(names(partitions[1]), QStringLiteral("brick.L3.c0.r0 brick.L4.c0.r0"));
    EXPECT_EQ(names(partitions[2]), QStringLiteral("brick.L6.c0.r0 brick.L7.c0.r0"));
    EXPECT_TRUE(json[QStringLiteral("sections")].toArray()[0].toObject()[QStringLiteral("from")].isNull());

    // --apply fuses the three into the project it writes.
    const QString project = dir.filePath(QStringLiteral("split.unbolt"));
    const CliRun apply =
        cli({QStringLiteral("split-stack"), model, QStringLiteral("--separators"),
             brick(2) + QLatin1Char(',') + brick(5), QStringLiteral("--apply"), QStringLiteral("-o"), project});
    ASSERT_EQ(apply.status, 0) << apply.err.toStdString();
    EXPECT_EQ(unbolt::model::readProjectFile(project).partitions.size(), 3u);

    // One separator is not enough to find an axis.
    const CliRun one = cli({QStringLiteral("split-stack"), model, QStringLiteral("--separators"), brick(2)});
    EXPECT_EQ(one.status, 2);
    EXPECT_TRUE(one.err.startsWith(QStringLiteral("unbolt-cli: split-stack: "))) << one.err.toStdString();
}

// export on a model: preprocessed and planned on the fly, then the animated glTF (one animated
// node per part a step moves), the sequence JSON and the manual as PDF (pages as the layout says).
TEST(Cli, ExportWritesAnimatedGltfJsonAndManual)
{
    QTemporaryDir dir;
    const QString model = dir.filePath(QStringLiteral("press.glb"));
    ASSERT_EQ(cli({QStringLiteral("generate"), QStringLiteral("press"), QStringLiteral("-o"), model}).status, 0);
    const QString gltf = dir.filePath(QStringLiteral("press-animated.glb"));
    const QString json = dir.filePath(QStringLiteral("press.json"));
    const QString pdf = dir.filePath(QStringLiteral("press.pdf"));
    const QStringList coarse{QStringLiteral("--backend"), QStringLiteral("cpu"),     QStringLiteral("--broad"),
                             QStringLiteral("11"),        QStringLiteral("--dense"), QStringLiteral("5"),
                             QStringLiteral("--dual"),    QStringLiteral("8")};
    const CliRun run =
        cli(QStringList{QStringLiteral("export"), model, QStringLiteral("--gltf"), gltf, QStringLiteral("--json"), json,
                        QStringLiteral("--pdf"), pdf, QStringLiteral("--dpi"), QStringLiteral("100")} +
            coarse);
    ASSERT_EQ(run.status, 0) << run.err.toStdString();
    EXPECT_TRUE(run.err.contains(QStringLiteral("export: PDF 100%"))) << run.err.toStdString();

    QFile jsonFile(json);
    ASSERT_TRUE(jsonFile.open(QIODevice::ReadOnly));
    const QJsonObject sequence = QJsonDocument::fromJson(jsonFile.readAll()).object();
    const QJsonArray steps = sequence[QStringLiteral("steps")].toArray();
    ASSERT_FALSE(steps.isEmpty());
    std::set<int> moved;
    for (const QJsonValue& step : steps)
        for (const QJsonValue& part : step.toObject()[QStringLiteral("parts")].toArray())
            moved.insert(part.isObject() ? part.toObject()[QStringLiteral("index")].toInt() : part.toInt());

    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(gltf.toStdString(), 0);
    ASSERT_TRUE(scene) << importer.GetErrorString();
    ASSERT_EQ(scene->mNumAnimations, 1u);
    EXPECT_EQ(scene->mAnimations[0]->mNumChannels, unsigned(moved.size()));

    QProcess info;
    info.start(QStringLiteral("pdfinfo"), {pdf});
    ASSERT_TRUE(info.waitForFinished(30000));
    const QString text = QString::fromUtf8(info.readAllStandardOutput());
    const QRegularExpressionMatch pages = QRegularExpression(QStringLiteral("Pages:\\s+(\\d+)")).match(text);
    ASSERT_TRUE(pages.hasMatch()) << text.toStdString();
    // A cover, then four steps a page.
    EXPECT_EQ(pages.captured(1).toInt(), 1 + (int(steps.size()) + 3) / 4);

    // Bad options are bad input.
    EXPECT_EQ(cli({QStringLiteral("export"), model, QStringLiteral("--grid"), QStringLiteral("0x2"),
                   QStringLiteral("--pdf"), pdf})
                  .status,
              2);
    EXPECT_EQ(cli({QStringLiteral("export"), model}).status, 2);
}

// export --html: the web manual's folder (its contents are tested in tests/model and, in a
// browser, in tests/web); a build without three.js says so as bad input.
TEST(Cli, ExportWritesTheWebManual)
{
    QTemporaryDir dir;
    const QString model = dir.filePath(QStringLiteral("container.glb"));
    ASSERT_EQ(cli({QStringLiteral("generate"), QStringLiteral("container"), QStringLiteral("-o"), model}).status, 0);
    const QString folder = dir.filePath(QStringLiteral("web"));
    const CliRun run =
        cli({QStringLiteral("export"), model, QStringLiteral("--html"), folder, QStringLiteral("--manual-title"),
             QStringLiteral("Container"), QStringLiteral("--backend"), QStringLiteral("cpu"), QStringLiteral("--broad"),
             QStringLiteral("11"), QStringLiteral("--dense"), QStringLiteral("5")});
    if (!unbolt::model::webManualAvailable()) {
        EXPECT_EQ(run.status, 2);
        EXPECT_TRUE(run.err.contains(QStringLiteral("npm ci"))) << run.err.toStdString();
        GTEST_SKIP() << "built without three.js";
    }
    ASSERT_EQ(run.status, 0) << run.err.toStdString();
    EXPECT_TRUE(run.err.contains(QStringLiteral("export: HTML 100%"))) << run.err.toStdString();
    for (const char* name : {"index.html", "unbolt-manual.js", "manual-data.js", "model-data.js", "model.glb"})
        EXPECT_TRUE(QFileInfo::exists(folder + QLatin1Char('/') + QLatin1String(name))) << name;
    QFile page(folder + QStringLiteral("/index.html"));
    ASSERT_TRUE(page.open(QIODevice::ReadOnly));
    EXPECT_TRUE(page.readAll().contains("<title>Container</title>"));
}

}  // namespace
