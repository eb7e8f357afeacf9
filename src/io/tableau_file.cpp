#include "io/tableau_file.hpp"

#include "io/tableau_module.h"

#include <fmt/format.h>

#include <Eigen/Core>
#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace odesim {
namespace {

/// The module's two functions.
struct TableauModule {
    OdesimReadTableau read = nullptr;
    OdesimEvaluateCoefficient evaluate = nullptr;
};

/// The module, loaded once (thread-safe: a function-local static). Throws TableauReaderMissing, naming
/// where it looked, when none can be loaded.
const TableauModule& tableau_module() {
    static const TableauModule module = [] {
        std::string looked;
        for (const std::filesystem::path& path : tableau_module_paths()) {
            if (void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL)) {
                TableauModule m;
                m.read = reinterpret_cast<OdesimReadTableau>(dlsym(handle, ODESIM_READ_TABLEAU));
                m.evaluate = reinterpret_cast<OdesimEvaluateCoefficient>(dlsym(handle, ODESIM_EVALUATE_COEFFICIENT));
                if (m.read != nullptr && m.evaluate != nullptr) {
                    return m;
                }
                looked += (looked.empty() ? "" : "; ") + path.string() + ": not odesim's tableau reader";
                continue;
            }
            looked += (looked.empty() ? "" : "; ") + std::string(dlerror());
        }
        throw TableauReaderMissing(
            fmt::format("tableau files: cannot load {} ({}); reinstall odesim", tableau_module_file, looked));
    }();
    return module;
}

} // namespace

std::vector<std::filesystem::path> tableau_module_paths() {
    std::vector<std::filesystem::path> paths;
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) {
        return paths;
    }
    const std::filesystem::path bin = exe.parent_path();
    paths.push_back((bin / ODESIM_MODULES_FROM_BIN / tableau_module_file).lexically_normal());
    paths.push_back(bin / tableau_module_file);
    // The build tree's module, for an executable inside that tree only: an installed odesim never loads it.
    const std::filesystem::path tree = ODESIM_BUILD_TREE;
    const bool in_tree = std::mismatch(tree.begin(), tree.end(), bin.begin(), bin.end()).first == tree.end();
    if (in_tree && bin != tree) {
        paths.push_back(tree / tableau_module_file);
    }
    return paths;
}

Coefficient evaluate_coefficient(const std::string& expression) {
    double value = 0.0;
    char problem[256];
    if (tableau_module().evaluate(expression.c_str(), &value, problem, sizeof problem) != 0) {
        return {value, {}};
    }
    return {std::nullopt, problem};
}

TableauFile parse_tableau_file(std::string_view text, const std::string& source) {
    OdesimTableauRecord record{};
    const int ok = tableau_module().read(text.data(), text.size(), source.c_str(), &record);
    // The module's strings are malloc'd by the same libc: freed here whatever the outcome.
    const auto take = [](char*& s) {
        std::string taken = s != nullptr ? s : "";
        std::free(s);
        s = nullptr;
        return taken;
    };
    std::string name = take(record.name), summary = take(record.summary), error = take(record.error);
    if (ok == 0) {
        throw TableauFileError(error);
    }
    TableauFile file;
    Tableau& t = file.tableau;
    t.name = std::move(name);
    t.summary = std::move(summary);
    const int s = record.stages;
    t.a = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(record.a, s, s);
    t.b = Eigen::Map<const Eigen::VectorXd>(record.b, s);
    t.c = Eigen::Map<const Eigen::VectorXd>(record.c, s);
    if (record.has_b_hat != 0) {
        t.b_hat = Eigen::Map<const Eigen::VectorXd>(record.b_hat, s);
    }
    if (record.has_order != 0) {
        file.declared_order = record.order;
    }
    return file;
}

TableauFile read_tableau_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw TableauFileError(fmt::format("{}: cannot be read; allowed: a readable tableau file", path));
    }
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) {
        throw TableauFileError(fmt::format("{}: cannot be read; allowed: a readable tableau file", path));
    }
    return parse_tableau_file(text.str(), path);
}

} // namespace odesim
