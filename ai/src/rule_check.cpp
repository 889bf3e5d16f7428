// Checks a read brain file: classifies clauses, enforces the unary one-variable subset, reads declarations.
#include <algorithm>
#include <map>
#include <optional>

#include "rule_front.hpp"

namespace deixis::ai::detail {

std::string indicator(const PredicateInfo& p) { return quoteAtom(p.name) + "/" + std::to_string(p.arity); }

namespace {

constexpr std::size_t kMaxAlternatives = 256;  // `;` expansion bound: keeps a typo from exploding

class Checker {
public:
    Checker(const CompileOptions& options, Front& front) : opt_(options), f_(front) {}

    void clause(const Term& t) {
        if (t.isCompound(":-", 1)) return directive(t.args[0]);
        if (t.isCompound("?-", 1)) return error(t, "queries '?-' are not allowed in brain files");
        if (t.isCompound(":-", 2)) return rule(t.args[0], &t.args[1]);
        if (t.isCompound("goal", 3) || t.isCompound("goal", 4)) return goal(t);
        if (t.isCompound("precondition", 2)) return precondition(t);
        if (t.isCompound("behavior", 3)) return behavior(t);
        if (t.isCompound("sensor", 1) || t.isCompound("function", 1) || t.isCompound("output", 1))
            return declare(t.name, t.args[0]);
        rule(t, nullptr);
    }

    void finish() {
        std::vector<bool> defined(f_.spec.predicates.size(), false);
        for (const SourceRule& r : f_.rules) defined[static_cast<std::size_t>(r.rule.head)] = true;
        // A plain rule file (no declarations, or eval mode): what no rule defines is a host-written input.
        if (opt_.evalMode || !f_.hasDeclarations) {
            for (std::size_t i = 0; i < f_.spec.predicates.size(); ++i) {
                PredicateInfo& p = f_.spec.predicates[i];
                if (p.kind == PredicateKind::Derived && !defined[i])
                    p.kind = p.arity ? PredicateKind::Sensory : PredicateKind::Nullary;
            }
            return;
        }
        // Brain mode: a predicate something reads but nothing writes is always false; say so.
        for (const std::string& h : attemptedHeads_) {
            auto it = index_.find(h);
            if (it != index_.end()) defined[static_cast<std::size_t>(it->second)] = true;  // already reported
        }
        for (std::size_t i = 0; i < f_.spec.predicates.size(); ++i) {
            const PredicateInfo& p = f_.spec.predicates[i];
            if (p.kind == PredicateKind::Derived && !defined[i])
                f_.diagnostics.push_back({opt_.fileName, p.line, p.col, Severity::Warning,
                                          indicator(p) + " is neither a sensor nor defined by a rule: it is "
                                                         "always false (declare it with :- sensor(" +
                                                         indicator(p) + ") if the host writes it)"});
        }
    }

private:
    void error(const Term& at, std::string msg) { diag(at.line, at.col, Severity::Error, std::move(msg)); }
    void diag(int line, int col, Severity s, std::string msg) {
        f_.diagnostics.push_back({opt_.fileName, line, col, s, std::move(msg)});
    }

    static std::string show(const Term& t) {
        switch (t.kind) {
            case Term::Kind::Atom: return quoteAtom(t.name);
            case Term::Kind::Var: case Term::Kind::Int: case Term::Kind::Float: return t.name;
            case Term::Kind::List: return "[...]";
            case Term::Kind::Compound: return quoteAtom(t.name) + "/" + std::to_string(t.args.size());
        }
        return t.name;
    }

    // Look up or create predicate name/arity; reports an arity mismatch at `at`. Returns -1 on error.
    int use(const std::string& name, int arity, const Term& at, PredicateKind newKind = PredicateKind::Derived) {
        auto it = index_.find(name);
        if (it == index_.end()) {
            PredicateInfo p;
            p.name = name;
            p.arity = arity;
            p.kind = newKind;
            p.line = at.line;
            p.col = at.col;
            index_[name] = static_cast<int>(f_.spec.predicates.size());
            f_.spec.predicates.push_back(std::move(p));
            return static_cast<int>(f_.spec.predicates.size()) - 1;
        }
        const PredicateInfo& p = f_.spec.predicates[static_cast<std::size_t>(it->second)];
        if (p.arity != arity) {
            error(at, "arity mismatch: " + quoteAtom(name) + "/" + std::to_string(arity) + " used here, but " +
                          indicator(p) + " at line " + std::to_string(p.line) + ":" + std::to_string(p.col));
            return -1;
        }
        return it->second;
    }

    // ---- rules -------------------------------------------------------------------------------------
    struct ClauseVar {
        std::string name;
        int line = 0, col = 0;
        bool set = false;
    };

    // Checks an argument term; returns false after reporting. Tracks the clause's one variable.
    bool argument(const Term& a, ClauseVar& var, const char* where) {
        if (a.kind == Term::Kind::Var) {
            bool anonymous = a.name == "_";
            if (!var.set) {
                var = {anonymous ? "_#" + std::to_string(a.line) + ":" + std::to_string(a.col) : a.name, a.line,
                       a.col, true};
                return true;
            }
            if (!anonymous && a.name == var.name) return true;
            std::string first = var.name[0] == '_' && var.name.size() > 1 && var.name[1] == '#' ? "_" : var.name;
            error(a, "second variable " + a.name + " in the clause: rules are over one variable (" + first +
                         " at line " + std::to_string(var.line) + ":" + std::to_string(var.col) + ")" +
                         (anonymous ? "; each _ is a new variable" : ""));
            return false;
        }
        if (a.kind == Term::Kind::Compound || a.kind == Term::Kind::List) {
            error(a, std::string("compound argument ") + show(a) + " in " + where + ": arguments are one variable");
            return false;
        }
        error(a, "constant argument " + show(a) + " in " + where +
                     ": rules range over one variable (ground facts about objects belong in the FACTS file / "
                     "the host's sensors)");
        return false;
    }

    // An atom or p(Arg) used as a literal/head: name and arity, or nullopt after reporting.
    std::optional<std::pair<std::string, int>> atomShape(const Term& t, const char* what) {
        if (t.kind == Term::Kind::Atom) return std::make_pair(t.name, 0);
        if (t.kind == Term::Kind::Compound) {
            if (t.args.size() > 1) {
                error(t, show(t) + ": only unary and nullary predicates are supported (one bit per slot)");
                return std::nullopt;
            }
            return std::make_pair(t.name, 1);
        }
        if (t.kind == Term::Kind::Var) error(t, std::string("a variable cannot be ") + what);
        else error(t, show(t) + " cannot be " + what);
        return std::nullopt;
    }

    struct Lit {
        const Term* atom;
        bool negated;
    };
    using Alternatives = std::vector<std::vector<Lit>>;

    bool isControl(const std::string& n) const {
        return n == "->" || n == "*->" || n == "=" || n == "\\=" || n == "==" || n == "\\==" || n == "<" ||
               n == ">" || n == "=<" || n == ">=" || n == "is" || n == "=:=" || n == "=\\=" || n == "=.." ||
               n == "!" || n == "call" || n == "findall" || n == "forall";
    }

    // Body to disjunctive normal form over literals; false after reporting.
    bool body(const Term& t, Alternatives& out) {
        if (t.isCompound(",", 2)) {
            Alternatives a, b;
            if (!body(t.args[0], a) || !body(t.args[1], b)) return false;
            out.clear();
            for (const auto& x : a)
                for (const auto& y : b) {
                    std::vector<Lit> c = x;
                    c.insert(c.end(), y.begin(), y.end());
                    out.push_back(std::move(c));
                }
        } else if (t.isCompound(";", 2)) {
            Alternatives a, b;
            if (!body(t.args[0], a) || !body(t.args[1], b)) return false;
            out = std::move(a);
            out.insert(out.end(), b.begin(), b.end());
        } else if (t.isCompound("\\+", 1)) {
            const Term& a = t.args[0];
            if (a.isCompound(",", 2) || a.isCompound(";", 2) || a.isCompound("\\+", 1)) {
                error(t, "\\+ applies to one atom here: write \\+ p(X), \\+ q(X) or define a helper predicate");
                return false;
            }
            if (a.isAtom("true") || a.isAtom("false") || a.isAtom("fail")) {
                out = a.isAtom("true") ? Alternatives{} : Alternatives{{}};
                return true;
            }
            if ((a.kind == Term::Kind::Compound || a.kind == Term::Kind::Atom) && isControl(a.name)) return control(a);
            if (!atomShape(a, "negated")) return false;
            out = {{Lit{&a, true}}};
        } else if (t.isAtom("true")) {
            out = {{}};
        } else if (t.isAtom("false") || t.isAtom("fail")) {
            out = {};
        } else {
            if ((t.kind == Term::Kind::Compound || t.kind == Term::Kind::Atom) && isControl(t.name)) return control(t);
            if (!atomShape(t, "a goal in a rule body")) return false;
            out = {{Lit{&t, false}}};
        }
        if (out.size() > kMaxAlternatives) {
            error(t, "the body expands to more than " + std::to_string(kMaxAlternatives) +
                         " alternatives: split it into helper predicates");
            return false;
        }
        return true;
    }

    bool control(const Term& t) {
        error(t, "'" + t.name + "' is not supported in rule bodies (only atoms, ',', ';' and \\+)");
        return false;
    }

    void rule(const Term& head, const Term* bodyTerm) {
        auto shape = atomShape(head, "the head of a clause");
        if (!shape) return;
        const auto& [name, arity] = *shape;
        attemptedHeads_.push_back(name);
        if (name == "," || name == ";" || name == "\\+" || name == "true" || name == "false" || name == "fail" ||
            isControl(name))
            return error(head, "cannot define the built-in " + quoteAtom(name) + "/" + std::to_string(arity));
        ClauseVar var;
        bool ok = true;
        if (arity == 1) ok = argument(head.args[0], var, bodyTerm ? "a rule head" : "a fact");
        Alternatives alts = {{}};
        if (bodyTerm && !body(*bodyTerm, alts)) ok = false;
        if (!bodyTerm && arity == 1 && !ok) return;
        // Literals: arguments and arities (all alternatives share the literals' terms).
        std::map<const Term*, int> litPred;
        for (const auto& alt : alts)
            for (const Lit& l : alt) {
                if (litPred.count(l.atom)) continue;
                const Term& a = *l.atom;
                int la = a.kind == Term::Kind::Compound ? 1 : 0;
                if (la == 1 && !argument(a.args[0], var, "a rule body")) ok = false;
                if (arity == 0 && la == 1) {
                    error(a, "nullary head " + quoteAtom(name) + "/0 cannot depend on unary " + show(a) +
                                 ": that asks whether any slot holds it, which per-slot rules cannot express");
                    ok = false;
                }
                int p = use(a.name, la, a);
                if (p >= 0 && f_.spec.predicates[static_cast<std::size_t>(p)].kind == PredicateKind::Function) {
                    error(a, indicator(f_.spec.predicates[static_cast<std::size_t>(p)]) +
                                 " is a function (a per-slot number), not a predicate: rules cannot test it");
                    ok = false;
                }
                if (p < 0) ok = false;
                litPred[l.atom] = p;
            }
        int h = use(name, arity, head);
        if (h < 0) return;
        PredicateKind hk = f_.spec.predicates[static_cast<std::size_t>(h)].kind;
        if (hk != PredicateKind::Derived) {
            return error(head, indicator(f_.spec.predicates[static_cast<std::size_t>(h)]) + " is declared " +
                                   (hk == PredicateKind::Function ? "a function" : "a sensor") +
                                   ": the host writes it, so no rule may define it");
        }
        if (!ok) return;
        for (const auto& alt : alts) {
            SourceRule r;
            r.rule.head = h;
            r.rule.line = head.line;
            r.rule.col = head.col;
            for (const Lit& l : alt) {
                r.rule.body.push_back({litPred[l.atom], l.negated});
                r.literalPos.emplace_back(l.atom->line, l.atom->col);
            }
            f_.rules.push_back(std::move(r));
        }
    }

    // ---- directives and declarations ---------------------------------------------------------------
    void directive(const Term& d) {
        static const char* const kIgnored[] = {"dynamic", "table", "discontiguous", "multifile", "ensure_loaded",
                                               "use_module", "set_prolog_flag", "style_check", "initialization",
                                               "module"};
        if ((d.isCompound("sensor", 1) || d.isCompound("function", 1) || d.isCompound("output", 1)))
            return declare(d.name, d.args[0]);
        for (const char* n : kIgnored)
            if ((d.kind == Term::Kind::Compound || d.kind == Term::Kind::Atom) && d.name == n) return;
        diag(d.line, d.col, Severity::Warning,
             "unknown directive " + show(d) + " ignored (known: sensor/1, function/1, output/1)");
    }

    void declare(const std::string& what, const Term& spec) {
        f_.hasDeclarations = true;
        if (spec.kind == Term::Kind::List) {
            for (const Term& e : spec.args) declare(what, e);
            return;
        }
        if (spec.isCompound(",", 2)) {
            declare(what, spec.args[0]);
            declare(what, spec.args[1]);
            return;
        }
        if (!spec.isCompound("/", 2) || spec.args[0].kind != Term::Kind::Atom ||
            spec.args[1].kind != Term::Kind::Int)
            return error(spec, what + " expects name/arity (e.g. hero/1) or a list of them, found " + show(spec));
        // Compared as read (any size), converted once known to be 0 or 1: 200000000000000000000 is no int.
        const double written = spec.args[1].number;
        const int arity = written == 0 ? 0 : written == 1 ? 1 : -1;
        const std::string& name = spec.args[0].name;
        if (arity < 0)
            return error(spec.args[1], quoteAtom(name) + "/" + spec.args[1].name +
                                           ": only unary and nullary predicates are supported");
        if (what == "function" && arity != 1)
            return error(spec.args[1], "a function is per slot: declare it as " + quoteAtom(name) + "/1");
        bool existed = index_.count(name) > 0;
        int p = use(name, arity, spec.args[0]);
        if (p < 0) return;
        PredicateInfo& info = f_.spec.predicates[static_cast<std::size_t>(p)];
        if (what == "output") {
            f_.outputs.push_back(p);
            return;
        }
        PredicateKind k = what == "function" ? PredicateKind::Function
                                             : (arity == 0 ? PredicateKind::Nullary : PredicateKind::Sensory);
        bool defined = std::any_of(f_.rules.begin(), f_.rules.end(),
                                   [&](const SourceRule& r) { return r.rule.head == p; });
        if (defined)
            return error(spec.args[0], indicator(info) + " is defined by rules above, so it cannot be a " + what);
        if (existed && info.kind != PredicateKind::Derived && info.kind != k)
            return error(spec.args[0], indicator(info) + " is already declared as another kind");
        if (k == PredicateKind::Function && info.kind != PredicateKind::Function) f_.spec.functions.push_back(p);
        info.kind = k;
    }

    // A predicate named in a declaration by its bare name (`near`): known arity, else a new unary one.
    int named(const Term& t, const char* role) {
        if (t.kind != Term::Kind::Atom) {
            error(t, std::string(role) + " must be a predicate name (an atom such as near), found " + show(t));
            return -1;
        }
        auto it = index_.find(t.name);
        int p = it == index_.end() ? use(t.name, 1, t) : it->second;
        if (f_.spec.predicates[static_cast<std::size_t>(p)].kind == PredicateKind::Function) {
            error(t, indicator(f_.spec.predicates[static_cast<std::size_t>(p)]) + " is a function, not a predicate");
            return -1;
        }
        return p;
    }

    std::optional<double> number(const Term& t, const char* role) {
        if (t.kind == Term::Kind::Int || t.kind == Term::Kind::Float) return t.number;
        error(t, std::string(role) + " must be a number, found " + show(t));
        return std::nullopt;
    }

    void goal(const Term& t) {
        f_.hasDeclarations = true;
        GoalDecl g;
        g.line = t.line;
        g.col = t.col;
        g.predicate = named(t.args[0], "the goal's predicate");
        auto s = number(t.args[1], "the goal's strength");
        const Term& w = t.args[2];
        bool ok = g.predicate >= 0 && s.has_value();
        if (w.isAtom("true")) {
            g.when = truePredicate(w);
        } else if (w.isAtom("host")) {
            g.when = -1;
        } else {
            g.whenNegated = w.isCompound("\\+", 1);
            g.when = named(g.whenNegated ? w.args[0] : w, "the goal's condition (a predicate, true or host)");
            ok = ok && g.when >= 0;
        }
        if (t.args.size() == 4) {
            const Term& fn = t.args[3];
            auto it = fn.kind == Term::Kind::Atom ? index_.find(fn.name) : index_.end();
            if (it == index_.end() ||
                f_.spec.predicates[static_cast<std::size_t>(it->second)].kind != PredicateKind::Function) {
                error(fn, "the goal's scale must be a declared function (:- function(" + show(fn) + "/1).)");
                ok = false;
            } else {
                auto fi = std::find(f_.spec.functions.begin(), f_.spec.functions.end(), it->second);
                g.scaleFunction = static_cast<int>(fi - f_.spec.functions.begin());
            }
        }
        if (!ok) return;
        g.strength = *s;
        f_.spec.goals.push_back(g);
    }

    // The built-in '$true'/0 (all slots), defined by a fact rule the first time a goal says `true`.
    int truePredicate(const Term& at) {
        auto it = index_.find("$true");
        if (it != index_.end()) return it->second;
        int p = use("$true", 0, at);
        SourceRule r;
        r.rule.head = p;
        r.rule.line = at.line;
        r.rule.col = at.col;
        f_.rules.push_back(r);
        return p;
    }

    bool literalList(const Term& list, std::vector<RuleLiteral>& out, const char* role) {
        if (list.isAtom("[]")) return true;
        if (list.kind != Term::Kind::List) {
            error(list, std::string(role) + " must be a list such as [near, \\+ facing], found " + show(list));
            return false;
        }
        bool ok = true;
        for (const Term& e : list.args) {
            bool neg = e.isCompound("\\+", 1);
            int p = named(neg ? e.args[0] : e, "a condition");
            if (p < 0) ok = false;
            else out.push_back({p, neg});
        }
        return ok;
    }

    void precondition(const Term& t) {
        f_.hasDeclarations = true;
        PreconditionDecl d;
        d.line = t.line;
        d.col = t.col;
        d.predicate = named(t.args[0], "the precondition's predicate");
        bool ok = literalList(t.args[1], d.conditions, "the preconditions");
        for (const PreconditionDecl& o : f_.spec.preconditions)
            if (d.predicate >= 0 && o.predicate == d.predicate) {
                error(t, "preconditions of " + indicator(f_.spec.predicates[static_cast<std::size_t>(o.predicate)]) +
                             " are already declared at line " + std::to_string(o.line) + ":" + std::to_string(o.col) +
                             " (one ordered list per predicate)");
                ok = false;
            }
        if (d.predicate >= 0 && ok) f_.spec.preconditions.push_back(std::move(d));
    }

    void behavior(const Term& t) {
        f_.hasDeclarations = true;
        BehaviorDecl b;
        b.line = t.line;
        b.col = t.col;
        if (t.args[0].kind != Term::Kind::Atom)
            return error(t.args[0], "a behavior's name must be an atom, found " + show(t.args[0]));
        b.name = t.args[0].name;
        for (const BehaviorDecl& o : f_.spec.behaviors)
            if (o.name == b.name)
                return error(t.args[0], "behavior " + quoteAtom(b.name) + " is already declared at line " +
                                            std::to_string(o.line) + ":" + std::to_string(o.col));
        b.achieves = named(t.args[1], "the predicate a behavior achieves");
        const Term& list = t.args[2];
        bool ok = b.achieves >= 0;
        for (const BehaviorDecl& o : f_.spec.behaviors)
            if (ok && o.achieves == b.achieves) {
                error(t.args[1], indicator(f_.spec.predicates[static_cast<std::size_t>(b.achieves)]) +
                                     " is already achieved by behavior " + quoteAtom(o.name) + " (line " +
                                     std::to_string(o.line) + ":" + std::to_string(o.col) + ")");
                ok = false;
            }
        if (!list.isAtom("[]")) {
            if (list.kind != Term::Kind::List)
                return error(list, "a behavior's resources must be a list such as [resource(legs, 2)], found " +
                                       show(list));
            for (const Term& r : list.args) {
                if (!r.isCompound("resource", 2) || r.args[0].kind != Term::Kind::Atom) {
                    error(r, "expected resource(Name, Priority), found " + show(r));
                    ok = false;
                    continue;
                }
                auto pr = number(r.args[1], "a resource priority");
                if (!pr) {
                    ok = false;
                    continue;
                }
                int idx = f_.spec.findResource(r.args[0].name);
                if (idx < 0) {
                    idx = static_cast<int>(f_.spec.resources.size());
                    f_.spec.resources.push_back(r.args[0].name);
                }
                b.resources.push_back({idx, *pr});
            }
        }
        if (ok) f_.spec.behaviors.push_back(std::move(b));
    }

    const CompileOptions& opt_;
    Front& f_;
    std::map<std::string, int> index_;
    std::vector<std::string> attemptedHeads_;  // heads of every clause, checked or not
};

}  // namespace

Front checkClauses(const ReadResult& read, const CompileOptions& options) {
    Front f;
    f.diagnostics = read.diagnostics;
    Checker c(options, f);
    for (const Term& t : read.clauses) c.clause(t);
    c.finish();
    return f;
}

}  // namespace deixis::ai::detail
