// The C interface of odesim-coefficients.so (io/coefficient_module.cpp), the module that evaluates a
// tableau coefficient's arithmetic with muParser; io/tableau_file.cpp loads it with dlopen when a
// coefficient is a string.
#pragma once

#include <stddef.h>

extern "C" {

/// The name io/tableau_file.cpp looks up in the module.
#define ODESIM_EVALUATE_COEFFICIENT "odesim_evaluate_coefficient"

/// Evaluates `expression` (numbers, + - * /, signs, parentheses and sqrt): 1 and *value when it has a
/// value; else 0 and a one-line reason in `problem` (at most problem_size bytes, NUL-terminated).
int odesim_evaluate_coefficient(const char* expression, double* value, char* problem, size_t problem_size);
using OdesimEvaluateCoefficient = decltype(&odesim_evaluate_coefficient);
}
