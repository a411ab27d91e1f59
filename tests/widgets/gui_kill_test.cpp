// Crash safety of the workstation itself (label `slow`): `mien` killed outright (SIGKILL) at random
// moments while it saves a project or exports a head, and while it autosaves; every file it was
// writing is afterwards the previous one or the new one, whole and loadable, and the recovery file
// brings the last autosaved edit back.
#include "core/base/rng.h"
#include "core/io/atomic_file.h"
#include "core/io/scene_io.h"
#include "core/project/project_file.h"
#include "core/sample/sample_head.h"
#include "tests/support/sanitizers.h"
#include "tests/support/temp_dir.h"
#include "widgets/document/document.h"
#include "widgets/main_window.h"

#include <QElapsedTimer>
#include <QFileInfo>
#include <QImage>
#include <QProcess>
#include <QSignalSpy>
#include <QTest>

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <csignal>
#include <filesystem>
#include <functional>
#include <iostream>
#include <thread>

namespace mien::widgets {

namespace {

QProcessEnvironment childEnvironment(const test::TempDir& dir) {
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert("MIEN_RECOVERY_DIR", QString::fromStdString(dir.file("recovery")));
  env.insert("XDG_CONFIG_HOME", QString::fromStdString(dir.file("config")));  // not the user's settings
  // A sanitized `mien` loads the GL driver, which exits holding allocations LeakSanitizer cannot
  // attribute (see qt_main.cpp): as in the widget tests, its other checks stay on, the leak check off.
  const QString asan = env.value("ASAN_OPTIONS");
  env.insert("ASAN_OPTIONS", asan.isEmpty() ? QStringLiteral("detect_leaks=0") : asan + QStringLiteral(":detect_leaks=0"));
  return env;
}

bool hasTemporaryOf(const std::string& target, qint64 pid);

// Starts `mien` with `args`, waits for `marker` on its stderr (and, given a `target`, for the
// temporary file its write of `target` makes), then kills it `delay` seconds later (or lets it finish
// when it exits first). Returns whether it was killed before exiting by itself.
bool killAfterMarker(const QStringList& args, const QProcessEnvironment& env, const QString& marker, double delay,
                     const std::string& target = {}) {
  QProcess child;
  child.setProcessEnvironment(env);
  child.start(QStringLiteral(MIEN_GUI), args);
  if (!child.waitForStarted(10000)) {
    ADD_FAILURE() << "mien did not start";
    return false;
  }
  QByteArray err;
  QElapsedTimer t;
  t.start();
  while (!err.contains(marker.toUtf8()) && child.state() != QProcess::NotRunning && t.elapsed() < 120000) {
    child.waitForReadyRead(50);
    err += child.readAllStandardError();
  }
  if (!err.contains(marker.toUtf8())) {
    ADD_FAILURE() << "mien never printed '" << marker.toStdString() << "': " << err.toStdString();
    child.kill();
    child.waitForFinished(10000);
    return false;
  }
  const qint64 pid = child.processId();
  if (!target.empty()) {  // the write has begun once its temporary file is there
    QElapsedTimer w;
    w.start();
    const auto running = [pid] {  // not exited yet (looked at without reaping it)
      siginfo_t info{};
      return ::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == 0;
    };
    while (!hasTemporaryOf(target, pid) && running() && w.elapsed() < 60000)
      std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  std::this_thread::sleep_for(std::chrono::duration<double>(delay));
  ::kill(static_cast<pid_t>(pid), SIGKILL);  // a zombie until reaped below, so the pid is still this one's
  child.waitForFinished(10000);
  return child.exitStatus() == QProcess::CrashExit;
}

// Runs `mien` with `args` to its end; returns the seconds from `marker` to the exit, or -1.
double timeAfterMarker(const QStringList& args, const QProcessEnvironment& env, const QString& marker) {
  QProcess child;
  child.setProcessEnvironment(env);
  child.start(QStringLiteral(MIEN_GUI), args);
  if (!child.waitForStarted(10000)) return -1;
  QByteArray err;
  QElapsedTimer total;
  total.start();
  QElapsedTimer since;
  while (child.state() != QProcess::NotRunning && total.elapsed() < 180000) {
    child.waitForReadyRead(20);
    err += child.readAllStandardError();
    if (!since.isValid() && err.contains(marker.toUtf8())) since.start();
  }
  if (child.state() != QProcess::NotRunning || child.exitCode() != 0 || !since.isValid()) {
    std::cerr << err.toStdString();
    child.kill();
    child.waitForFinished(10000);
    return -1;
  }
  return static_cast<double>(since.elapsed()) / 1000.0;
}

// Left-over temporary files of writes to `target` (killed writers leave them; the next write removes them).
int temporaryFiles(const std::string& target) {
  const std::filesystem::path p(target);
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(p.parent_path()))
    if (e.path().filename().string().rfind("." + p.filename().string() + ".tmp-", 0) == 0) ++n;
  return n;
}

bool hasTemporaryOf(const std::string& target, qint64 pid) {
  const std::filesystem::path p(target);
  const std::string prefix = "." + p.filename().string() + ".tmp-" + std::to_string(pid) + "-";
  for (const auto& e : std::filesystem::directory_iterator(p.parent_path()))
    if (e.path().filename().string().rfind(prefix, 0) == 0) return true;
  return false;
}

void writeSmallHead(const std::string& path) {
  SampleHeadOptions o;
  o.vertices = 2000;
  o.rig = false;
  o.expressions = false;
  exportScene(makeSampleHead(o).scene, path);
}

struct Trials {
  int killed = 0;    // killed before the run ended by itself
  int midWrite = 0;  // killed while the file was being written (a temporary file was left)
  int finished = 0;  // the new file was in place
};

// Runs of `args` per kind of write: 50, or 10 in the sanitized tree, where each run of `mien` takes
// several seconds.
constexpr int kTrials = test::kSanitized ? 10 : 50;

// kTrials runs of `args`, killed at random moments: every other run anywhere from `marker` to the run's end,
// the others a few milliseconds into the write itself (once its temporary file appears). After each,
// `isNew` reads the file (the previous or the new one, never anything else) and says which it is.
Trials killTrials(const QStringList& args, const QProcessEnvironment& env, const QString& marker, const std::string& target,
                  const std::string& previousBytes, const std::function<bool(int trial)>& isNew, std::uint64_t seed) {
  const double span = timeAfterMarker(args, env, marker);
  EXPECT_GT(span, 0.0) << "a full run failed";
  writeFileAtomic(target, previousBytes);
  Rng rng(seed);
  Trials t;
  for (int trial = 0; trial < kTrials && span > 0; ++trial) {
    const int before = temporaryFiles(target);
    const bool inWrite = trial % 2 == 1;
    t.killed += killAfterMarker(args, env, marker, inWrite ? rng.uniform(0.0, 0.004) : rng.uniform(0.0, span),
                                inWrite ? target : std::string())
                    ? 1
                    : 0;
    t.midWrite += temporaryFiles(target) > before ? 1 : 0;
    if (isNew(trial)) {
      ++t.finished;
      writeFileAtomic(target, previousBytes);  // the previous file again, so every trial can tell
    }
  }
  return t;
}

}  // namespace

TEST(GuiSlow, KilledSavesAndExportsNeverLeaveAPartialFile) {
  test::TempDir dir;
  const QProcessEnvironment env = childEnvironment(dir);
  const std::string small = dir.file("small.glb");
  writeSmallHead(small);
  const int smallVertices = importScene(small).scene.totalVertices();

  // Saving: the previous project holds the small head (by reference), the new one the sample's two
  // heads embedded.
  const std::string project = dir.file("work.mien");
  ASSERT_GT(timeAfterMarker({"--open", QString::fromStdString(small), "--save-as", QString::fromStdString(project)}, env,
                            "mien: saving"),
            0.0);
  const std::string previousProject = readFile(project);
  const Trials saves = killTrials(
      {"--sample", "--save-as", QString::fromStdString(project)}, env, "mien: saving", project, previousProject,
      [&](int trial) {
        try {
          const Project p = loadProject(project);
          EXPECT_TRUE(p.meshes.size() == 1 || p.meshes.size() == 2) << "trial " << trial;
          return p.meshes.size() == 2;
        } catch (const std::exception& e) {
          ADD_FAILURE() << "save trial " << trial << ": " << e.what();
          return false;
        }
      },
      21);

  // Exporting: the previous file is the small head, the new one a 200,000-vertex sample template with
  // its shapes and rig (tens of megabytes: the write takes long enough to be hit; built with the
  // sanitizers, which slow the writer, half of it does).
  const std::string big = dir.file("big.glb");
  {
    SampleHeadOptions o;
    o.vertices = test::kSanitized ? 100000 : 200000;
    exportScene(makeSampleHead(o).scene, big);
  }
  const std::string exported = dir.file("head.glb");
  const std::string previousHead = readFile(small);
  int newVertices = -1;
  const Trials exports = killTrials(
      {"--open", QString::fromStdString(big), "--export", QString::fromStdString(exported)}, env, "mien: exporting", exported,
      previousHead,
      [&](int trial) {
        try {
          const int n = importScene(exported).scene.totalVertices();
          if (n != smallVertices && newVertices < 0) newVertices = n;
          EXPECT_TRUE(n == smallVertices || n == newVertices) << "trial " << trial << ": " << n;
          return n != smallVertices;
        } catch (const std::exception& e) {
          ADD_FAILURE() << "export trial " << trial << ": " << e.what();
          return false;
        }
      },
      22);

  std::cout << "saves: " << saves.killed << " killed, " << saves.midWrite << " mid-write, " << saves.finished
            << " finished; exports: " << exports.killed << " killed, " << exports.midWrite << " mid-write, " << exports.finished
            << " finished\n";
  // Most trials were killed on the way, many while the file was being written.
  EXPECT_GT(saves.killed + exports.killed, 2 * kTrials * 7 / 10);
  EXPECT_GT(saves.midWrite, kTrials / 5);
  EXPECT_GT(exports.midWrite, kTrials / 5);
  // The next write of each file cleans up what the killed ones left.
  ASSERT_GT(
      timeAfterMarker({"--sample", "--save-as", QString::fromStdString(project), "--export", QString::fromStdString(exported)},
                      env, "mien: saving"),
      0.0);
  EXPECT_EQ(temporaryFiles(project), 0);
  EXPECT_EQ(temporaryFiles(exported), 0);
  EXPECT_EQ(loadProject(project).meshes.size(), 2u);
}

// Autosave under SIGKILL: `mien` opens a head and rigs it (two edits), autosaving every second, and is
// killed at random moments, 20 times (12 in the sanitized tree). The recovery file, when there is one, always loads and holds
// the head, rigged or not yet; killed after the rig was autosaved, the next start brings the rig back.
TEST(GuiSlow, AutosaveBringsBackTheLastEditAfterAKill) {
  test::TempDir dir;
  QProcessEnvironment env = childEnvironment(dir);
  env.insert("MIEN_AUTOSAVE_SECONDS", "1");
  const std::string head = dir.file("head.obj");
  writeSmallHead(head);
  const std::string recovery = dir.file("recovery/recovery.mien");
  const auto recoveredBones = [&]() -> int {  // -1: no recovery file
    if (!std::filesystem::exists(recovery)) return -1;
    const Project p = loadProject(recovery);
    if (!p.find("template")) return -2;
    const SourceMesh* rig = p.find("rig");  // the Bones panel's result: the rigged head
    return rig && rig->scene ? static_cast<int>(rig->scene->skeleton.joints.size()) : 0;
  };
  const QStringList args{"--open", QString::fromStdString(head), "--auto-rig"};
  Rng rng(5);
  int rigged = 0, unrigged = 0, none = 0;
  for (int trial = 0; trial < (test::kSanitized ? 12 : 20); ++trial) {
    std::filesystem::remove(recovery);
    QProcess child;
    child.setProcessEnvironment(env);
    child.start(QStringLiteral(MIEN_GUI), args);
    ASSERT_TRUE(child.waitForStarted(10000));
    // Killed at random within the first 6 s, or (the last trials) once the rig is in the recovery file.
    QElapsedTimer t;
    t.start();
    const bool last = trial >= 15;
    const double at = rng.uniform(0.5, 6.0);
    while (t.elapsed() < (last ? 120000 : at * 1000)) {
      QTest::qWait(50);
      if (last && std::filesystem::exists(recovery)) {
        try {
          if (recoveredBones() > 0) break;
        } catch (const std::exception&) {  // a reader may meet the file between writes: it is renamed whole
          ADD_FAILURE() << "trial " << trial << ": the recovery file did not load while mien ran";
        }
      }
    }
    ::kill(static_cast<pid_t>(child.processId()), SIGKILL);
    child.waitForFinished(10000);
    int bones = -3;
    try {
      bones = recoveredBones();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "trial " << trial << ": " << e.what();
    }
    EXPECT_GE(bones, -1) << "trial " << trial;
    (bones > 0 ? rigged : bones == 0 ? unrigged : none)++;
    if (last) {
      ASSERT_GT(bones, 0) << "trial " << trial << ": the rig never reached the recovery file";
    }
  }
  std::cout << "recovery after a kill: " << rigged << " rigged, " << unrigged << " not yet rigged, " << none
            << " not yet written\n";

  // The next start offers the work back and brings the last edit (the rig) back, unsaved.
  qputenv("MIEN_RECOVERY_DIR", QByteArray::fromStdString(dir.file("recovery")));
  MainWindow w;
  qunsetenv("MIEN_RECOVERY_DIR");
  ASSERT_TRUE(w.recoveryAvailable());
  QSignalSpy loaded(&w, &MainWindow::sceneLoaded);
  w.restoreRecovery();
  ASSERT_TRUE(loaded.wait(20000));
  ASSERT_NE(w.document()->primaryMesh(), nullptr);
  EXPECT_EQ(w.document()->primaryMesh()->path, head);
  const SourceMesh* rig = w.document()->project().find("rig");
  ASSERT_NE(rig, nullptr);
  EXPECT_GT(rig->scene->skeleton.joints.size(), 5u);
  EXPECT_TRUE(w.document()->isModified());
}

}  // namespace mien::widgets

namespace mien::widgets {

// The scripted save and export report a failure on stderr with exit code 3, and write nothing.
TEST(ScriptedRun, SaveAsAndExportFailuresExitWithCode3AndWriteNothing) {
  test::TempDir dir;
  const QProcessEnvironment env = childEnvironment(dir);
  for (const QStringList& args : {QStringList{"--sample", "--save-as", QString::fromStdString(dir.file("missing/work.mien"))},
                                  QStringList{"--sample", "--export", QString::fromStdString(dir.file("missing/head.glb"))}}) {
    QProcess child;
    child.setProcessEnvironment(env);
    child.start(QStringLiteral(MIEN_GUI), args);
    ASSERT_TRUE(child.waitForFinished(120000)) << args.join(' ').toStdString();
    const std::string err = child.readAllStandardError().toStdString();
    EXPECT_EQ(child.exitStatus(), QProcess::NormalExit);
    EXPECT_EQ(child.exitCode(), 3) << err;
    EXPECT_NE(err.find("folder does not exist"), std::string::npos) << err;
    EXPECT_FALSE(std::filesystem::exists(dir.file("missing"))) << args.join(' ').toStdString();
  }
}

}  // namespace mien::widgets

namespace mien::widgets {

TEST(ScriptedRun, PanelBringsAPanelForwardForTheScreenshotAndAnUnknownOneIsRefused) {
  test::TempDir dir;
  const QProcessEnvironment env = childEnvironment(dir);
  QProcess bad;
  bad.setProcessEnvironment(env);
  bad.start(QStringLiteral(MIEN_GUI),
            {"--sample", "--panel", "nosuch", "--screenshot", QString::fromStdString(dir.file("x.png"))});
  ASSERT_TRUE(bad.waitForFinished(120000));
  EXPECT_EQ(bad.exitCode(), 2);
  EXPECT_NE(bad.readAllStandardError().toStdString().find("no panel 'nosuch'"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir.file("x.png")));
  QProcess good;
  good.setProcessEnvironment(env);
  good.start(QStringLiteral(MIEN_GUI),
             {"--sample", "--panel", "fit", "--size", "1280x720", "--screenshot", QString::fromStdString(dir.file("fit.png"))});
  ASSERT_TRUE(good.waitForFinished(120000));
  EXPECT_EQ(good.exitCode(), 0) << good.readAllStandardError().toStdString();
  const QImage shot(QString::fromStdString(dir.file("fit.png")));
  EXPECT_EQ(shot.size(), QSize(1280, 720));  // the window fits the size asked for
}

}  // namespace mien::widgets
