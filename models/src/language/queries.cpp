// Queries and standalone predicates against a checked system.
#include "language/compiler.hpp"

namespace gotiga::models::language {

const char* query_kind_name(QueryKind kind) {
  switch (kind) {
    case QueryKind::E_reach:
      return "E<>";
    case QueryKind::A_safety:
      return "A[]";
    case QueryKind::E_always:
      return "E[]";
    case QueryKind::A_eventually:
      return "A<>";
    case QueryKind::leads_to:
      return "-->";
    case QueryKind::control_reach:
      return "control: A<>";
    case QueryKind::control_safety:
      return "control: A[]";
    case QueryKind::control_until:
      return "control: A[ U ]";
    case QueryKind::control_weak_until:
      return "control: A[ W ]";
    case QueryKind::cooperative_reach:
      return "E<> control: A<>";
    case QueryKind::cooperative_until:
      return "E<> control: A[ U ]";
    case QueryKind::control_buchi:
      return "control: A[] A<>";
    case QueryKind::control_time_optimal:
      return "control_t*";
    case QueryKind::unsupported:
      return "unsupported";
  }
  return "unsupported";
}

bool is_control_query(QueryKind kind) {
  return kind == QueryKind::control_reach || kind == QueryKind::control_safety ||
         kind == QueryKind::control_until || kind == QueryKind::control_weak_until ||
         kind == QueryKind::control_buchi || kind == QueryKind::control_time_optimal ||
         is_cooperative_query(kind);
}

bool is_cooperative_query(QueryKind kind) {
  return kind == QueryKind::cooperative_reach || kind == QueryKind::cooperative_until;
}

namespace {
QueryKind map_kind(QuerySyntaxKind k) {
  switch (k) {
    case QuerySyntaxKind::E_reach:
      return QueryKind::E_reach;
    case QuerySyntaxKind::A_safety:
      return QueryKind::A_safety;
    case QuerySyntaxKind::E_always:
      return QueryKind::E_always;
    case QuerySyntaxKind::A_eventually:
      return QueryKind::A_eventually;
    case QuerySyntaxKind::leads_to:
      return QueryKind::leads_to;
    case QuerySyntaxKind::control_reach:
      return QueryKind::control_reach;
    case QuerySyntaxKind::control_safety:
      return QueryKind::control_safety;
    case QuerySyntaxKind::control_until:
      return QueryKind::control_until;
    case QuerySyntaxKind::control_weak_until:
      return QueryKind::control_weak_until;
    case QuerySyntaxKind::cooperative_reach:
      return QueryKind::cooperative_reach;
    case QuerySyntaxKind::cooperative_until:
      return QueryKind::cooperative_until;
    case QuerySyntaxKind::control_buchi:
      return QueryKind::control_buchi;
    case QuerySyntaxKind::control_time_optimal:
      return QueryKind::control_time_optimal;
    case QuerySyntaxKind::unsupported:
      return QueryKind::unsupported;
  }
  return QueryKind::unsupported;
}

bool blank(const std::string& s) {
  return s.find_first_not_of(" \t\r\n") == std::string::npos;
}
}  // namespace

std::vector<CheckedQuery> check_queries(CheckedSystem& system, const std::vector<Query>& queries,
                                        Diagnostics& diagnostics) {
  std::vector<CheckedQuery> result;
  if (!system.scopes || !system.scopes->system) {
    diagnostics.error({}, "queries can only be checked against a system that was checked successfully");
    return result;
  }
  Compiler c(system, diagnostics);
  Scope& scope = *system.scopes->system;
  for (std::size_t i = 0; i < queries.size(); ++i) {
    const Query& q = queries[i];
    if (blank(q.formula.text)) continue;
    std::size_t errors = diagnostics.error_count();
    QuerySyntax s = parse_query(q.formula, system.scopes->type_names, diagnostics);
    if (diagnostics.error_count() != errors) continue;
    CheckedQuery cq;
    cq.index = static_cast<std::int32_t>(i);
    cq.document = &q;
    cq.formula = q.formula.text;
    cq.comment = q.comment.text;
    cq.where = q.formula.origin;
    cq.kind = map_kind(s.kind);
    if (cq.kind == QueryKind::unsupported) {
      cq.refusal = s.refusal.empty() ? "query kind '" + s.refused_kind + "' is not supported" : s.refusal;
      diagnostics.warning(s.where, cq.refusal);
      result.push_back(std::move(cq));
      continue;
    }
    c.source_text = q.formula.text;
    Mode m;
    m.query = true;
    m.context = "query";
    try {
      if (s.p) cq.p = c.compile_constraint(*s.p, scope, m, true);
      if (s.q) cq.q = c.compile_constraint(*s.q, scope, m, true);
      if (s.time_bound) {
        cq.time_bound = c.compile_root(*s.time_bound, scope, m);
        if (!cq.time_bound.constant || *cq.time_bound.constant < 0)
          c.error(s.time_bound->where,
                  "expected a constant non-negative integer as the time bound u of control_t*(u, g)");
      }
      if (s.time_heuristic) cq.time_heuristic = c.compile_root(*s.time_heuristic, scope, m);
      cq.uses_deadlock = cq.p.has_deadlock || cq.q.has_deadlock;
      if (cq.uses_deadlock && cq.kind != QueryKind::E_reach && cq.kind != QueryKind::A_safety)
        c.error(s.where, "'deadlock' is only allowed in E<> and A[] queries");
    } catch (const CompileError&) {
      continue;
    }
    result.push_back(std::move(cq));
  }
  return result;
}

Constraint compile_predicate(CheckedSystem& system, const Text& text, Diagnostics& diagnostics) {
  if (!system.scopes || !system.scopes->system) {
    diagnostics.error(text.origin, "predicates can only be compiled against a checked system");
    return {};
  }
  ExprShared e = parse_expression(text, system.scopes->type_names, diagnostics);
  if (!e) {
    if (text.text.find_first_not_of(" \t\r\n") == std::string::npos)
      diagnostics.error(text.origin, "expected a predicate, found an empty text");
    return {};
  }
  Compiler c(system, diagnostics);
  c.source_text = text.text;
  Mode m;
  m.query = true;
  m.context = "predicate";
  try {
    return c.compile_constraint(*e, *system.scopes->system, m, true);
  } catch (const CompileError&) {
    return {};
  }
}

Expression compile_expression(CheckedSystem& system, const Text& text, Diagnostics& diagnostics,
                              bool allow_side_effects) {
  if (!system.scopes || !system.scopes->system) {
    diagnostics.error(text.origin, "expressions can only be compiled against a checked system");
    return {};
  }
  ExprShared e = parse_expression(text, system.scopes->type_names, diagnostics);
  if (!e) {
    if (text.text.find_first_not_of(" \t\r\n") == std::string::npos)
      diagnostics.error(text.origin, "expected an expression, found an empty text");
    return {};
  }
  Compiler c(system, diagnostics);
  c.source_text = text.text;
  Mode m;
  m.query = true;
  m.side_effects = allow_side_effects;
  m.context = "expression";
  try {
    return c.compile_root(*e, *system.scopes->system, m);
  } catch (const CompileError&) {
    return {};
  }
}

}  // namespace gotiga::models::language
