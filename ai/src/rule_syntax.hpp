// Private: the Prolog-term reader of brain files (tokens with line:col, operator-precedence parser).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "deixis/ai/diagnostic.hpp"

namespace deixis::ai::detail {

/// A read Prolog term. Compound covers operators too (`:-`(H, B), `,`(A, B), `\+`(A), `/`(N, A)).
struct Term {
    enum class Kind { Atom, Var, Int, Float, Compound, List };
    Kind kind = Kind::Atom;
    std::string name;          // atom text, variable name, functor, or number text
    double number = 0.0;       // Int and Float
    std::vector<Term> args;    // Compound arguments or List elements
    int line = 0, col = 0;

    bool isAtom(std::string_view n) const { return kind == Kind::Atom && name == n; }
    bool isCompound(std::string_view n, std::size_t arity) const {
        return kind == Kind::Compound && name == n && args.size() == arity;
    }
};

/// Every clause (top-level term) of a file; clauses with syntax errors are skipped up to their `.`.
struct ReadResult {
    std::vector<Term> clauses;
    std::vector<Diagnostic> diagnostics;
};

/// Read a whole file of clauses. `file` is only used to label diagnostics.
ReadResult readClauses(std::string_view text, std::string_view file);

/// Atom as SWI-Prolog's writeq prints it: bare when it is a plain lowercase identifier, else quoted.
std::string quoteAtom(std::string_view name);

}  // namespace deixis::ai::detail
