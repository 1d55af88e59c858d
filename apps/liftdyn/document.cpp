// The values, tables and documents of output.hpp, and the checked write to stdout.
#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "distributed.hpp"
#include "liftdyn/io/lift_data.hpp"
#include "liftdyn/shiplift/stability.hpp"
#include "output.hpp"

namespace liftdyn::cli {

Format parse_format(const std::string& text) {
  if (text == "table") return Format::kTable;
  if (text == "csv") return Format::kCsv;
  if (text == "json") return Format::kJson;
  throw std::invalid_argument("--format must be table, csv or json, got '" + text + "'");
}

namespace {

/// -0 is written as 0, in single numbers and in lists alike.
Numbers without_negative_zero(Numbers v) {
  for (double& x : v) x += 0.0;
  return v;
}

}  // namespace

Value::Value(double v) {
  if (std::isfinite(v)) data_ = v + 0.0;
}
Value::Value(Numbers v) : data_(std::make_shared<Numbers>(without_negative_zero(std::move(v)))) {}
Value::Value(NumberRows v) {
  for (Numbers& row : v) row = without_negative_zero(std::move(row));
  data_ = std::make_shared<NumberRows>(std::move(v));
}
Value::Value(Texts v) : data_(std::make_shared<Texts>(std::move(v))) {}
Value::Value(Group v) : data_(std::make_shared<Group>(std::move(v))) {}
Value::Value(Table v) : data_(std::make_shared<Table>(std::move(v))) {}

const std::string& Value::text() const {
  static const std::string empty;
  const std::string* held = std::get_if<std::string>(&data_);
  return held ? *held : empty;
}

Value number(double value) { return Value(value); }
Value number(const std::optional<double>& value) { return value ? number(*value) : Value(nullptr); }
Value tri_state(TriState value) { return field_value(flag(value)); }

Value field_value(const FieldValue& value) {
  if (const auto* x = std::get_if<double>(&value)) return Value(*x);
  if (const auto* n = std::get_if<std::int64_t>(&value)) return Value(*n);
  if (const auto* f = std::get_if<Flag>(&value))
    return *f ? Value(**f) : Value(enum_name(TriState::kUnresolved));
  if (const auto* t = std::get_if<std::string>(&value)) return Value(*t);
  return Value(nullptr);
}

void Table::add_row(std::vector<Value> row) {
  if (row.size() != columns.size())
    throw std::logic_error(
        fmt::format("output: row of {} values for {} columns", row.size(), columns.size()));
  rows.push_back(std::move(row));
}

void Document::add(std::string name, std::string unit, Value value) {
  entries.push_back({std::move(name), std::move(unit), std::move(value)});
}

void Document::add_entries(std::vector<Entry> more) {
  for (Entry& e : more) entries.push_back(std::move(e));
}

std::vector<Entry> nest_dotted(std::vector<Entry> entries) {
  std::vector<Entry> out;
  for (Entry& e : entries) {
    const std::size_t dot = e.name.find('.');
    if (dot == std::string::npos) {
      out.push_back(std::move(e));
      continue;
    }
    const std::string group = e.name.substr(0, dot);
    auto at = std::find_if(out.begin(), out.end(), [&](const Entry& x) {
      return x.name == group && x.value.kind() == Value::Kind::kGroup;
    });
    if (at == out.end()) {
      out.push_back({group, "", Group{}});
      at = out.end() - 1;
    }
    std::vector<Entry> members = at->value.group().entries;
    members.push_back({e.name.substr(dot + 1), std::move(e.unit), std::move(e.value)});
    at->value = Group{nest_dotted(std::move(members))};
  }
  return out;
}

void insert_after(std::vector<Entry>& entries, const std::string& after, Entry entry) {
  const auto at =
      std::find_if(entries.begin(), entries.end(), [&](const Entry& e) { return e.name == after; });
  if (at == entries.end()) throw std::logic_error("output: no entry '" + after + "' to insert after");
  entries.insert(at + 1, std::move(entry));
}

Table& Document::add_table(std::string name) {
  entries.push_back({std::move(name), "", Table{}});
  return entries.back().value.table();
}

std::string escape_control_bytes(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7F)
      out += fmt::format("\\x{:02X}", byte);
    else
      out += c;
  }
  return out;
}

void write_stdout(const std::string& text) {
  if (!is_root_process()) return;  // under mpirun rank 0 prints
  errno = 0;
  const std::size_t written = std::fwrite(text.data(), 1, text.size(), stdout);
  if (written != text.size() || std::fflush(stdout) != 0 || std::ferror(stdout)) {
    const int error = errno;
    throw OutputError(
        fmt::format("cannot write the output to stdout: {}", error ? std::strerror(error) : "write failed"));
  }
}

namespace {

[[noreturn]] void fail_output(const std::string& path, const std::string& reason) {
  throw OutputError(fmt::format("--output: cannot write '{}': {}", escape_for_message(path), reason));
}

/// The directory a relative or absolute path is in ("." for a bare name).
std::string directory_of(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

/// Writes all of text to fd; the errno of the failure, or 0.
int write_all(int fd, const std::string& text) {
  for (std::size_t done = 0; done < text.size();) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return n < 0 ? errno : ENOSPC;
    done += static_cast<std::size_t>(n);
  }
  return 0;
}

}  // namespace

std::string output_file_problem(const std::string& path) {
  if (path.empty()) return "the file name is empty";
  const auto problem = [&](const std::string& reason) {
    return fmt::format("cannot write '{}': {}", escape_for_message(path), reason);
  };
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return problem("it is a directory");
  const std::string directory = directory_of(path);
  if (!std::filesystem::is_directory(directory, ec)) return problem("its directory does not exist");
  if (access(directory.c_str(), W_OK) != 0) return problem(std::strerror(errno));
  if (access(path.c_str(), F_OK) == 0 && access(path.c_str(), W_OK) != 0)
    return problem(std::strerror(errno));
  return "";
}

void write_file(const std::string& path, const std::string& text) {
  if (!is_root_process()) return;  // under mpirun rank 0 writes
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    // A device or pipe (/dev/null, a FIFO) cannot be replaced by a rename: written directly, checked.
    const int fd = open(path.c_str(), O_WRONLY);
    if (fd < 0) fail_output(path, std::strerror(errno));
    const int error = write_all(fd, text);
    if (close(fd) != 0 && error == 0) fail_output(path, std::strerror(errno));
    if (error != 0) fail_output(path, std::strerror(error));
    return;
  }
  std::string temporary = path + ".tmp.XXXXXX";
  const int fd = mkstemp(temporary.data());
  if (fd < 0) fail_output(path, std::strerror(errno));
  const auto give_up = [&](int error) {
    close(fd);
    unlink(temporary.c_str());
    fail_output(path, std::strerror(error));
  };
  if (const int error = write_all(fd, text)) give_up(error);
  // A file made by mkstemp is private (0600): give it the mode a new file of the user would have.
  const mode_t mask = umask(0);
  umask(mask);
  if (fchmod(fd, 0666 & ~mask) != 0 || fsync(fd) != 0) give_up(errno);
  if (close(fd) != 0) {
    const int error = errno;
    unlink(temporary.c_str());
    fail_output(path, std::strerror(error));
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const int error = errno;
    unlink(temporary.c_str());
    fail_output(path, std::strerror(error));
  }
}

void add_output_option(CLI::App* command, std::optional<std::string>& file) {
  command
      ->add_option("--output", file,
                   "write the result to FILE instead of stdout (whole or not at all; under mpirun rank 0 "
                   "writes it, and a failed write exits 2)")
      ->check(CLI::Validator([](std::string& path) { return output_file_problem(path); }, "FILE"));
}

void emit(const Document& document, Format format, const std::optional<std::string>& file) {
  if (file)
    write_file(*file, render(document, format));
  else
    write_stdout(render(document, format));
  if (document.refused_rows) throw CommandFailure(*document.refused_rows, kExitUsage);
  if (document.numerical_failure) throw CommandFailure(*document.numerical_failure, kExitNumerical);
}

}  // namespace liftdyn::cli
