// The C interface of odesim-tableau.so (io/tableau_module.cpp), the module that reads tableau files: the
// TOML with toml++, each arithmetic coefficient with muParser. io/tableau_file.cpp loads it with dlopen
// the first time a tableau is read. Only C types cross, so that odesim and the module need not share a C++
// runtime. Strings it returns are malloc'd (the same libc serves both), for the caller to free.
#pragma once

#include <stddef.h>

extern "C" {

/// The names io/tableau_file.cpp looks up in the module.
#define ODESIM_READ_TABLEAU "odesim_read_tableau"
#define ODESIM_EVALUATE_COEFFICIENT "odesim_evaluate_coefficient"

/// The most stages a tableau may have (max_tableau_stages, io/tableau_file.hpp).
#define ODESIM_TABLEAU_MAX_STAGES 16

/// A tableau file, read.
struct OdesimTableauRecord {
    int stages;                                                      ///< s, the length of b
    double a[ODESIM_TABLEAU_MAX_STAGES * ODESIM_TABLEAU_MAX_STAGES]; ///< s × s, row by row
    double b[ODESIM_TABLEAU_MAX_STAGES];
    double c[ODESIM_TABLEAU_MAX_STAGES];
    double b_hat[ODESIM_TABLEAU_MAX_STAGES]; ///< when has_b_hat
    int has_b_hat;
    int order; ///< the declared order, when has_order
    int has_order;
    char* name;    ///< malloc'd
    char* summary; ///< malloc'd ("" when the file has none)
    char* error;   ///< malloc'd: the one-line refusal, when the file is refused
};

/// Reads the tableau file `text` (`size` bytes) named `source` in messages: 1 and the record, or 0 and
/// record->error (io/tableau_file.hpp's parse_tableau_file says what is checked).
int odesim_read_tableau(const char* text, size_t size, const char* source, OdesimTableauRecord* record);
using OdesimReadTableau = decltype(&odesim_read_tableau);

/// Evaluates `expression` (numbers, + - * /, signs, parentheses and sqrt): 1 and *value when it has a
/// value; else 0 and a one-line reason in `problem` (at most problem_size bytes, NUL-terminated).
int odesim_evaluate_coefficient(const char* expression, double* value, char* problem, size_t problem_size);
using OdesimEvaluateCoefficient = decltype(&odesim_evaluate_coefficient);
}
