#include "tests/faults/ChildProcess.h"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace tmsarch::faults {
namespace {

std::string makeTemp(const char* pattern) {
  std::string path = std::string("/tmp/") + pattern;
  if (::mkdtemp(path.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  // Traversable by the unprivileged user of the permission tests.
  ::chmod(path.c_str(), 0755);
  return path;
}

}  // namespace

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

ChildProcess::ChildProcess(const std::vector<std::string>& args, int uid) {
  const std::string folder = makeTemp("tmsarch-child-XXXXXX");
  outPath_ = folder + "/stdout";
  errPath_ = folder + "/stderr";
  std::vector<std::string> argv{TMSARCH_CLI_PATH};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> cargv;
  for (auto& a : argv) cargv.push_back(a.data());
  cargv.push_back(nullptr);
  start_ = std::chrono::steady_clock::now();
  pid_ = ::fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    const int out = ::open(outPath_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(errPath_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out < 0 || err < 0) ::_exit(125);
    ::dup2(out, 1);
    ::dup2(err, 2);
    ::setenv("QT_QPA_PLATFORM", "offscreen", 1);
    if (uid >= 0 && (::setgid(uid) != 0 || ::setuid(uid) != 0)) ::_exit(126);
    ::execv(cargv[0], cargv.data());
    ::_exit(127);
  }
}

ChildProcess::~ChildProcess() {
  if (!done_ && pid_ > 0) {
    ::kill(pid_, SIGKILL);
    int status = 0;
    ::waitpid(pid_, &status, 0);
  }
  std::error_code ignored;
  std::filesystem::remove_all(std::filesystem::path(outPath_).parent_path(), ignored);
}

bool ChildProcess::running() {
  if (done_) return false;
  int status = 0;
  struct rusage usage {};
  const pid_t r = ::wait4(pid_, &status, WNOHANG, &usage);
  if (r == 0) return true;
  done_ = true;
  peakMiB_ = usage.ru_maxrss / 1024.0;
  if (WIFSIGNALED(status)) {
    signalled_ = true;
    code_ = 128 + WTERMSIG(status);
  } else {
    code_ = WEXITSTATUS(status);
  }
  return false;
}

bool ChildProcess::waitForStderr(const std::string& text, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (err().find(text) != std::string::npos) return true;
    if (!running()) return err().find(text) != std::string::npos;
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  return false;
}

void ChildProcess::signal(int sig) {
  if (!done_) ::kill(pid_, sig);
}

int ChildProcess::wait(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (running()) {
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid_, SIGKILL);
      while (running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return code_;
}

double ChildProcess::elapsedSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

std::string ChildProcess::out() const {
  return readText(outPath_);
}
std::string ChildProcess::err() const {
  return readText(errPath_);
}

Finished runCli(const std::vector<std::string>& args, int uid, std::chrono::milliseconds timeout) {
  ChildProcess child(args, uid);
  Finished f;
  f.code = child.wait(timeout);
  f.seconds = child.elapsedSeconds();
  f.peakMiB = child.peakMemoryMiB();
  f.out = child.out();
  f.err = child.err();
  return f;
}

ScratchFolder::ScratchFolder() : path_(makeTemp("tmsarch-faults-XXXXXX")) {}

ScratchFolder::~ScratchFolder() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

std::string smallProject() {
  return std::string(TMSARCH_FAULTS_DATA_DIR) + "/small-project.json";
}

}  // namespace tmsarch::faults
