// Reads brain files: a tokenizer with line:col on every token and an operator-precedence Prolog term parser.
#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <optional>

#include "rule_syntax.hpp"

namespace deixis::ai::detail {
namespace {

enum class Tok { Atom, QuotedAtom, Var, Int, Float, String, Punct, End, Eof, Bad };

struct Token {
    Tok kind = Tok::Eof;
    std::string text;
    int line = 0, col = 0;
    bool layoutBefore = false;  // whitespace/comment right before: `foo (` is not a call
};

bool isSymbolChar(char c) {
    switch (c) {
        case '+': case '-': case '*': case '/': case '\\': case '^': case '<': case '>': case '=':
        case '~': case ':': case '.': case '?': case '@': case '#': case '&': case '$':
            return true;
        default:
            return false;
    }
}
bool isAlnum(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

class Lexer {
public:
    // A byte-order mark is skipped, not lexed: it is not a character of the first token nor a column.
    Lexer(std::string_view text, std::string_view file, std::vector<Diagnostic>& diags)
        : s_(text), file_(file), diags_(diags), start_(text.size() - withoutByteOrderMark(text).size()),
          pos_(start_) {}

    Token next() {
        bool layout = skipLayout();
        Token t;
        t.line = line_;
        t.col = col_;
        t.layoutBefore = layout || pos_ == start_;
        if (pos_ >= s_.size()) {
            t.kind = Tok::Eof;
            return t;
        }
        char c = s_[pos_];
        if (std::isdigit(static_cast<unsigned char>(c))) return number(t);
        if (c == '_' || std::isupper(static_cast<unsigned char>(c))) {
            t.kind = Tok::Var;
            while (pos_ < s_.size() && isAlnum(s_[pos_])) t.text += advance();
            return t;
        }
        if (std::islower(static_cast<unsigned char>(c))) {
            t.kind = Tok::Atom;
            while (pos_ < s_.size() && isAlnum(s_[pos_])) t.text += advance();
            return t;
        }
        if (c == '\'' || c == '"' || c == '`') return quoted(t, c);
        if (c == '(' || c == ')' || c == '[' || c == ']' || c == '{' || c == '}' || c == ',' || c == '|') {
            t.kind = Tok::Punct;
            t.text = advance();
            return t;
        }
        if (c == '!' || c == ';') {
            t.kind = Tok::Atom;
            t.text = advance();
            return t;
        }
        if (c == '.' && (pos_ + 1 >= s_.size() || std::isspace(static_cast<unsigned char>(s_[pos_ + 1])) ||
                         s_[pos_ + 1] == '%')) {
            t.kind = Tok::End;
            t.text = advance();
            return t;
        }
        if (isSymbolChar(c)) {
            t.kind = Tok::Atom;
            while (pos_ < s_.size() && isSymbolChar(s_[pos_])) t.text += advance();
            return t;
        }
        t.kind = Tok::Bad;
        t.text = advance();
        return t;
    }

    int line() const { return line_; }
    int col() const { return col_; }

private:
    char advance() {
        char c = s_[pos_++];
        if (c == '\n') {
            ++line_;
            col_ = 1;
        } else {
            ++col_;
        }
        return c;
    }

    bool skipLayout() {
        bool any = false;
        while (pos_ < s_.size()) {
            char c = s_[pos_];
            if (std::isspace(static_cast<unsigned char>(c))) {
                advance();
                any = true;
            } else if (c == '%') {
                while (pos_ < s_.size() && s_[pos_] != '\n') advance();
                any = true;
            } else if (c == '/' && pos_ + 1 < s_.size() && s_[pos_ + 1] == '*') {
                int l = line_, k = col_;
                advance();
                advance();
                bool closed = false;
                while (pos_ < s_.size()) {
                    if (s_[pos_] == '*' && pos_ + 1 < s_.size() && s_[pos_ + 1] == '/') {
                        advance();
                        advance();
                        closed = true;
                        break;
                    }
                    advance();
                }
                if (!closed) diags_.push_back({std::string(file_), l, k, Severity::Error, "unterminated /* comment"});
                any = true;
            } else {
                break;
            }
        }
        return any;
    }

    Token number(Token& t) {
        t.kind = Tok::Int;
        while (pos_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[pos_]))) t.text += advance();
        if (pos_ + 1 < s_.size() && s_[pos_] == '.' && std::isdigit(static_cast<unsigned char>(s_[pos_ + 1]))) {
            t.kind = Tok::Float;
            t.text += advance();
            while (pos_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[pos_]))) t.text += advance();
        }
        if (pos_ < s_.size() && (s_[pos_] == 'e' || s_[pos_] == 'E')) {
            std::size_t p = pos_ + 1;
            if (p < s_.size() && (s_[p] == '+' || s_[p] == '-')) ++p;
            if (p < s_.size() && std::isdigit(static_cast<unsigned char>(s_[p]))) {
                t.kind = Tok::Float;
                while (pos_ < p) t.text += advance();
                while (pos_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[pos_]))) t.text += advance();
            }
        }
        return t;
    }

    Token quoted(Token& t, char q) {
        t.kind = q == '\'' ? Tok::QuotedAtom : Tok::String;
        advance();
        while (true) {
            if (pos_ >= s_.size()) {
                diags_.push_back({std::string(file_), t.line, t.col, Severity::Error,
                                  std::string("unterminated quoted text (missing ") + q + ")"});
                t.kind = Tok::Bad;
                return t;
            }
            char c = advance();
            if (c == q) {
                if (pos_ < s_.size() && s_[pos_] == q) {  // '' inside quotes is one quote
                    t.text += advance();
                    continue;
                }
                return t;
            }
            if (c == '\\' && pos_ < s_.size()) {
                char e = advance();
                switch (e) {
                    case 'n': t.text += '\n'; break;
                    case 't': t.text += '\t'; break;
                    case '\\': t.text += '\\'; break;
                    case '\'': t.text += '\''; break;
                    case '"': t.text += '"'; break;
                    case '`': t.text += '`'; break;
                    case '\n': break;  // continuation line
                    case '\r':  // continuation line ending in CRLF
                        if (pos_ < s_.size() && s_[pos_] == '\n') {
                            advance();
                            break;
                        }
                        [[fallthrough]];
                    default:
                        diags_.push_back({std::string(file_), line_, col_ - 2, Severity::Error,
                                          std::string("unsupported escape \\") + e + " in quoted atom"});
                }
                continue;
            }
            t.text += c;
        }
    }

    std::string_view s_;
    std::string_view file_;
    std::vector<Diagnostic>& diags_;
    std::size_t start_;  // first byte after any byte-order mark
    std::size_t pos_;
    int line_ = 1, col_ = 1;
};

struct OpDef {
    int prefix = 0;   // precedence as prefix operator, 0 = none
    bool prefixFy = false;
    int infix = 0;    // precedence as infix operator, 0 = none
    char infixType = 'x';  // 'l' yfx, 'r' xfy, 'x' xfx
};

OpDef opFor(std::string_view n) {
    OpDef d;
    if (n == ":-") { d.prefix = 1200; d.infix = 1200; }
    else if (n == "?-") { d.prefix = 1200; }
    else if (n == ";" || n == "|") { d.infix = 1100; d.infixType = 'r'; }
    else if (n == "->" || n == "*->") { d.infix = 1050; d.infixType = 'r'; }
    else if (n == ",") { d.infix = 1000; d.infixType = 'r'; }
    else if (n == "\\+") { d.prefix = 900; d.prefixFy = true; }
    else if (n == "dynamic" || n == "table" || n == "discontiguous" || n == "multifile") { d.prefix = 1150; }
    else if (n == "=" || n == "\\=" || n == "==" || n == "\\==" || n == "<" || n == ">" || n == "=<" ||
             n == ">=" || n == "is" || n == "=:=" || n == "=\\=" || n == "=..") { d.infix = 700; }
    else if (n == "+" || n == "-") { d.infix = 500; d.infixType = 'l'; d.prefix = 200; d.prefixFy = true; }
    else if (n == "*" || n == "/" || n == "//" || n == "mod") { d.infix = 400; d.infixType = 'l'; }
    return d;
}

struct SyntaxError {
    int line, col;
    std::string message;
};

// Deepest term the reader builds: brackets, arguments and operator chains together. Far beyond any brain
// a person writes (a 1000-literal rule body still fits), and it keeps the recursion of the reader, the
// checker and the term destructors within the stack whatever the bytes.
constexpr int kMaxNesting = 1000;

class Parser {
public:
    Parser(std::string_view text, std::string_view file, std::vector<Diagnostic>& diags)
        : lex_(text, file, diags), file_(file), diags_(diags) {
        tok_ = lex_.next();
    }

    ReadResult run() {
        ReadResult out;
        while (tok_.kind != Tok::Eof) {
            std::optional<SyntaxError> err;
            Term t;
            int prec = 0;
            const std::size_t lexerErrors = diags_.size();
            if (!parse(1200, t, prec, err) || !expectEnd(err)) {
                // An unterminated quote or comment was already reported by the lexer: one error is enough.
                if (diags_.size() == lexerErrors)
                    diags_.push_back({std::string(file_), err->line, err->col, Severity::Error, err->message});
                skipClause();
                continue;
            }
            out.clauses.push_back(std::move(t));
            shift();
        }
        return out;
    }

private:
    static std::string describe(const Token& t) {
        switch (t.kind) {
            case Tok::Eof: return "end of file";
            case Tok::End: return "end of clause '.'";
            case Tok::String: return "a string";
            case Tok::Bad: return "'" + t.text + "'";
            default: return "'" + t.text + "'";
        }
    }

    bool fail(std::optional<SyntaxError>& err, const Token& at, std::string msg) {
        if (!err) err = SyntaxError{at.line, at.col, std::move(msg)};
        return false;
    }

    bool tooDeep(std::optional<SyntaxError>& err) {
        return fail(err, tok_, "term nested too deeply (more than " + std::to_string(kMaxNesting) +
                                   " levels of brackets, arguments and operators)");
    }

    bool expectEnd(std::optional<SyntaxError>& err) {
        if (tok_.kind == Tok::End) return true;
        if (tok_.kind == Tok::Eof) {
            Token at = tok_;
            at.line = endLine_;
            at.col = endCol_;
            return fail(err, at, "missing '.' at the end of the clause");
        }
        std::string hint;
        if (tok_.line > endLine_) hint = " (missing '.' at the end of line " + std::to_string(endLine_) + "?)";
        return fail(err, tok_, "expected an operator or '.', found " + describe(tok_) + hint);
    }

    void skipClause() {
        while (tok_.kind != Tok::End && tok_.kind != Tok::Eof) shift();
        if (tok_.kind == Tok::End) shift();
    }

    bool isPunct(const Token& t, char c) const { return t.kind == Tok::Punct && t.text.size() == 1 && t.text[0] == c; }

    // Can `t` begin a term (used to decide whether a prefix operator has an operand)?
    bool startsTerm(const Token& t) const {
        switch (t.kind) {
            case Tok::Atom: {
                OpDef d = opFor(t.text);
                return !(d.infix && !d.prefix);
            }
            case Tok::QuotedAtom: case Tok::Var: case Tok::Int: case Tok::Float: case Tok::String: return true;
            case Tok::Punct: return isPunct(t, '(') || isPunct(t, '[') || isPunct(t, '{');
            default: return false;
        }
    }

    bool parseArgs(std::vector<Term>& args, char close, std::optional<SyntaxError>& err) {
        while (true) {
            Term a;
            int p = 0;
            if (!parse(999, a, p, err)) return false;
            args.push_back(std::move(a));
            if (isPunct(tok_, ',')) {
                shift();
                continue;
            }
            if (close == ']' && isPunct(tok_, '|'))
                return fail(err, tok_, "list tails [H|T] are not supported in brain files");
            if (isPunct(tok_, close)) {
                shift();
                return true;
            }
            return fail(err, tok_, std::string("expected ',' or '") + close + "', found " + describe(tok_));
        }
    }

    bool primary(int maxPrec, Term& out, int& outPrec, std::optional<SyntaxError>& err) {
        Token t = tok_;
        out.line = t.line;
        out.col = t.col;
        outPrec = 0;
        switch (t.kind) {
            case Tok::Int:
            case Tok::Float:
                out.kind = t.kind == Tok::Int ? Term::Kind::Int : Term::Kind::Float;
                out.name = t.text;
                out.number = std::strtod(t.text.c_str(), nullptr);
                shift();
                return true;
            case Tok::Var:
                out.kind = Term::Kind::Var;
                out.name = t.text;
                shift();
                return true;
            case Tok::String:
                return fail(err, t, "strings are not supported in brain files (use 'quoted atoms')");
            case Tok::Bad:
                return fail(err, t, "unexpected character " + describe(t));
            case Tok::End:
            case Tok::Eof:
                return fail(err, t, "unexpected " + describe(t) + ": a term is missing");
            case Tok::Punct:
                if (isPunct(t, '(')) {
                    shift();
                    int p = 0;
                    if (!parse(1200, out, p, err)) return false;
                    if (!isPunct(tok_, ')')) return fail(err, tok_, "expected ')', found " + describe(tok_));
                    shift();
                    return true;
                }
                if (isPunct(t, '[')) {
                    shift();
                    if (isPunct(tok_, ']')) {
                        out.kind = Term::Kind::Atom;
                        out.name = "[]";
                        shift();
                        return true;
                    }
                    out.kind = Term::Kind::List;
                    return parseArgs(out.args, ']', err);
                }
                if (isPunct(t, '{')) return fail(err, t, "curly-brace terms are not supported in brain files");
                return fail(err, t, "unexpected " + describe(t));
            case Tok::Atom:
            case Tok::QuotedAtom:
                break;
        }
        shift();
        return afterAtom(t, maxPrec, out, outPrec, err);
    }

    // The term an atom token `t` (just consumed) begins: functional notation, a negative number, a prefix
    // operator applied to its operand, or the plain atom.
    bool afterAtom(const Token& t, int maxPrec, Term& out, int& outPrec, std::optional<SyntaxError>& err) {
        out.kind = Term::Kind::Atom;
        out.name = t.text;
        if (isPunct(tok_, '(') && !tok_.layoutBefore) {
            shift();
            out.kind = Term::Kind::Compound;
            return parseArgs(out.args, ')', err);
        }
        if (t.kind == Tok::Atom && t.text == "-" && (tok_.kind == Tok::Int || tok_.kind == Tok::Float) &&
            !tok_.layoutBefore) {
            out.kind = tok_.kind == Tok::Int ? Term::Kind::Int : Term::Kind::Float;
            out.name = "-" + tok_.text;
            out.number = -std::strtod(tok_.text.c_str(), nullptr);
            shift();
            return true;
        }
        OpDef d = t.kind == Tok::Atom ? opFor(t.text) : OpDef{};
        if (d.prefix && startsTerm(tok_)) {
            int p = d.prefix > maxPrec ? 999 : d.prefix;
            int argMax = d.prefixFy ? p : p - 1;
            Term arg;
            int ap = 0;
            if (!parse(argMax, arg, ap, err)) return false;
            out.kind = Term::Kind::Compound;
            out.args.push_back(std::move(arg));
            outPrec = p;
            return true;
        }
        if (d.prefix || d.infix) outPrec = std::max(d.prefix, d.infix) > maxPrec ? 0 : std::max(d.prefix, d.infix);
        return true;
    }

    bool parse(int maxPrec, Term& out, int& outPrec, std::optional<SyntaxError>& err) {
        if (depth_ >= kMaxNesting) return tooDeep(err);
        struct Nested {
            int& depth;
            explicit Nested(int& d) : depth(d) { ++depth; }
            ~Nested() { --depth; }
        } nested(depth_);
        Term left;
        int leftPrec = 0;
        if (!primary(maxPrec, left, leftPrec, err)) return false;
        for (int chain = 1;; ++chain) {
            std::string name;
            if (tok_.kind == Tok::Atom) name = tok_.text;
            else if (isPunct(tok_, ',')) name = ",";
            else if (isPunct(tok_, '|')) name = "|";
            else break;
            OpDef d = opFor(name);
            if (!d.infix || d.infix > maxPrec) break;
            int leftMax = d.infixType == 'l' ? d.infix : d.infix - 1;
            int rightMax = d.infixType == 'r' ? d.infix : d.infix - 1;
            if (leftPrec > leftMax) break;
            if (depth_ + chain >= kMaxNesting) return tooDeep(err);  // a left-nested chain deepens the term too
            Token opTok = tok_;
            shift();
            Term right;
            int rp = 0;
            if (!parse(rightMax, right, rp, err)) return false;
            Term c;
            c.kind = Term::Kind::Compound;
            c.name = name == "|" ? ";" : name;
            c.line = opTok.line;
            c.col = opTok.col;
            c.args.push_back(std::move(left));
            c.args.push_back(std::move(right));
            left = std::move(c);
            leftPrec = d.infix;
        }
        out = std::move(left);
        outPrec = leftPrec;
        return true;
    }

    // Consume the current token; remember where it ended (a missing '.' is reported there, not at EOF).
    void shift() {
        endLine_ = lex_.line();
        endCol_ = lex_.col();
        tok_ = lex_.next();
    }

    Lexer lex_;
    int depth_ = 0;  // parse() calls in progress
    int endLine_ = 1, endCol_ = 1;
    std::string_view file_;
    std::vector<Diagnostic>& diags_;
    Token tok_;
};

}  // namespace

ReadResult readClauses(std::string_view text, std::string_view file) {
    std::vector<Diagnostic> diags;
    Parser p(text, file, diags);
    ReadResult r = p.run();
    // The lexer and parser both append; keep file order for the user.
    for (Diagnostic& d : diags) r.diagnostics.push_back(std::move(d));
    std::stable_sort(r.diagnostics.begin(), r.diagnostics.end(), [](const Diagnostic& a, const Diagnostic& b) {
        return a.line != b.line ? a.line < b.line : a.col < b.col;
    });
    return r;
}

std::string quoteAtom(std::string_view name) {
    bool bare = !name.empty() && std::islower(static_cast<unsigned char>(name[0]));
    for (char c : name) bare = bare && isAlnum(c);
    if (!bare && !name.empty()) {
        bool symbolic = true;
        for (char c : name) symbolic = symbolic && isSymbolChar(c);
        if (symbolic || name == "[]" || name == "!" || name == ";") bare = true;
    }
    if (bare) return std::string(name);
    std::string out = "'";
    for (char c : name) {
        if (c == '\'') out += "\\'";
        else if (c == '\\') out += "\\\\";
        else if (c == '\n') out += "\\n";
        else if (c == '\t') out += "\\t";
        else out += c;
    }
    out += '\'';
    return out;
}

}  // namespace deixis::ai::detail
