// Helpers for integration tests that start real processes: temporary folders, scenario files,
// child processes with bounded waits, summary.json and run-database queries.
#pragma once
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace skyfed::testing {

namespace fs = std::filesystem;

inline std::string bin(const std::string& name) { return std::string(SKYFED_BIN_DIR) + "/" + name; }

class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    std::string tmpl = (fs::temp_directory_path() / ("skyfed-" + tag + "-XXXXXX")).string();
    path_ = ::mkdtemp(tmpl.data());
  }
  ~TempDir() {
    std::error_code ec;
    if (!std::getenv("SKYFED_KEEP_TEST_DIRS")) fs::remove_all(path_, ec);
  }
  const std::string& path() const { return path_; }
  std::string file(const std::string& name, const std::string& content) const {
    const std::string p = path_ + "/" + name;
    fs::create_directories(fs::path(p).parent_path());
    std::ofstream(p) << content;
    return p;
  }

 private:
  std::string path_;
};

class Process {
 public:
  Process(const std::vector<std::string>& argv, const std::string& log_path,
          const std::vector<std::string>& prefix = {}) {
    std::vector<std::string> all = prefix;
    all.insert(all.end(), argv.begin(), argv.end());
    pid_ = ::fork();
    if (pid_ == 0) {
      ::setpgid(0, 0);
      FILE* f = std::fopen(log_path.c_str(), "a");
      if (f) {
        ::dup2(fileno(f), 1);
        ::dup2(fileno(f), 2);
      }
      std::vector<char*> args;
      for (auto& a : all) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      ::execvp(args[0], args.data());
      ::_exit(127);
    }
  }
  ~Process() {
    if (pid_ > 0 && !status_) {
      ::kill(-pid_, SIGKILL);
      ::kill(pid_, SIGKILL);
      int st;
      ::waitpid(pid_, &st, 0);
    }
  }
  pid_t pid() const { return pid_; }
  void signal(int sig) const { ::kill(pid_, sig); }
  // Exit status (128+signal for a signal); nullopt if still running after `timeout`.
  std::optional<int> wait(std::chrono::milliseconds timeout) {
    if (status_) return status_;
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      int st = 0;
      if (::waitpid(pid_, &st, WNOHANG) == pid_) {
        status_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
        return status_;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return std::nullopt;
  }
  bool running() { return !wait(std::chrono::milliseconds(0)).has_value(); }

 private:
  pid_t pid_ = -1;
  std::optional<int> status_;
};

// Runs `skyfed <args>` with its output in `log`; its exit status, or -1 when it did not end
// within the timeout (it is killed then).
inline int run_skyfed(const std::vector<std::string>& args, const std::string& log,
                      std::chrono::milliseconds timeout = std::chrono::seconds(300)) {
  std::vector<std::string> argv{bin("skyfed")};
  argv.insert(argv.end(), args.begin(), args.end());
  Process p(argv, log);
  return p.wait(timeout).value_or(-1);
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline nlohmann::json summary(const std::string& run_dir) {
  return nlohmann::json::parse(read_text(run_dir + "/summary.json"));
}

// Rows of a query as strings (NULL -> "NULL"), columns joined by '|'.
inline std::vector<std::string> query(const std::string& db_path, const std::string& sql) {
  sqlite3* db = nullptr;
  std::vector<std::string> rows;
  if (sqlite3_open_v2(db_path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    sqlite3_close(db);
    return rows;
  }
  sqlite3_stmt* st = nullptr;
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &st, nullptr) == SQLITE_OK) {
    while (sqlite3_step(st) == SQLITE_ROW) {
      std::string row;
      for (int c = 0; c < sqlite3_column_count(st); ++c) {
        if (c) row += "|";
        if (sqlite3_column_type(st, c) == SQLITE_BLOB) {
          const auto* b = static_cast<const unsigned char*>(sqlite3_column_blob(st, c));
          char hex[3];
          for (int i = 0; i < sqlite3_column_bytes(st, c); ++i) {
            std::snprintf(hex, sizeof hex, "%02x", b[i]);
            row += hex;
          }
        } else {
          const auto* t = sqlite3_column_text(st, c);
          row += t ? reinterpret_cast<const char*>(t) : "NULL";
        }
      }
      rows.push_back(row);
    }
  }
  sqlite3_finalize(st);
  sqlite3_close(db);
  return rows;
}

inline long long query_int(const std::string& db_path, const std::string& sql) {
  auto rows = query(db_path, sql);
  return rows.empty() ? -1 : std::stoll(rows.front());
}

// Polls `cond` every 20 ms until true or the timeout passes.
template <class F>
bool eventually(F cond, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (cond()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return cond();
}

}  // namespace skyfed::testing
