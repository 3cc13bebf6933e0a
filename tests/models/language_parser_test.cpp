#include <gtest/gtest.h>

#include "gotiga/models/language/lexer.hpp"
#include "gotiga/models/language/parser.hpp"
#include "language_test_support.hpp"

using namespace gotiga::models;
using namespace gotiga::models::language;
using gotiga::models::test::text;

TEST(Lexer, TokensCarryAbsolutePositions) {
  Diagnostics d;
  SourceLocation origin{"m.xml", 10, 20, "/nta/declaration"};
  auto tokens = tokenize("int x;\n  clock y; // c\n/* a\nb */ z <? 05", origin, d);
  ASSERT_FALSE(d.has_errors());
  ASSERT_GE(tokens.size(), 9u);
  EXPECT_EQ(tokens[0].text, "int");
  EXPECT_EQ(tokens[0].line, 10);
  EXPECT_EQ(tokens[0].column, 20);
  EXPECT_EQ(tokens[3].text, "clock");
  EXPECT_EQ(tokens[3].line, 11);
  EXPECT_EQ(tokens[3].column, 3);
  EXPECT_EQ(tokens[6].text, "z");
  EXPECT_EQ(tokens[6].line, 13);
  EXPECT_EQ(tokens[6].column, 6);
  EXPECT_EQ(tokens[7].text, "<?");
  EXPECT_EQ(tokens[8].kind, TokenKind::integer);
  EXPECT_EQ(tokens[8].value, 5);  // leading zero: decimal
  EXPECT_EQ(tokens.back().kind, TokenKind::end);
}

TEST(Lexer, BadCharacterAndUnterminatedComment) {
  Diagnostics d;
  tokenize("int x; ` /* open", SourceLocation{"m.xml", 1, 1, ""}, d);
  EXPECT_EQ(d.error_count(), 2u);
  EXPECT_NE(d.all()[0].message.find("unexpected character '`'"), std::string::npos);
  EXPECT_EQ(d.all()[0].where.column, 8);
  EXPECT_NE(d.all()[1].message.find("'*/'"), std::string::npos);
}

TEST(Parser, ErrorPositionInsideMultiLineDeclarationMapsToFile) {
  Diagnostics d;
  TypeNames types;
  // The declaration text starts at line 40, column 15 of the XML file.
  Text t = text("const int N = 3;\nint a[N];\nint b = ;\nclock c", "/nta/declaration", 40, 15);
  auto decls = parse_declarations(t, DeclarationContext::global, types, d);
  ASSERT_EQ(d.error_count(), 2u) << gotiga::models::test::errors_of(d);
  const auto& e1 = d.all()[0];
  EXPECT_EQ(e1.where.file, "test.xml");
  EXPECT_EQ(e1.where.line, 42);
  EXPECT_EQ(e1.where.column, 9);
  EXPECT_EQ(e1.where.element, "/nta/declaration");
  EXPECT_NE(e1.message.find("expected an expression"), std::string::npos) << e1.message;
  EXPECT_EQ(e1.format(), "test.xml:42:9: error: expected an expression, found ';' (in /nta/declaration)");
  const auto& e2 = d.all()[1];
  EXPECT_EQ(e2.where.line, 43);
  EXPECT_NE(e2.message.find("expected ';'"), std::string::npos) << e2.message;
  // The good declarations are still there.
  EXPECT_EQ(decls.size(), 2u);
}

TEST(Parser, DeclarationForms) {
  Diagnostics d;
  TypeNames types;
  auto decls = parse_declarations(
      text("typedef int[0,3] id_t; typedef struct { int a; bool b[2]; } S;\n"
           "const S s = { 1, { true, false } }; S t = { a: 2, b: {false, true} };\n"
           "meta int m; urgent broadcast chan go[id_t]; chan priority go[0] < default < go[1];\n"
           "int f(int &x, const int y[2]) { for (i : id_t) { x += i; } return x; }\n"
           "void g() { int i = 0; do { i++; } while (i < 3); while (true) { break; } for (;;) { break; } }\n"
           "hybrid clock h; double d;"),
      DeclarationContext::global, types, d);
  EXPECT_FALSE(d.has_errors()) << gotiga::models::test::errors_of(d);
  EXPECT_EQ(types.count("id_t"), 1u);
  EXPECT_EQ(types.count("S"), 1u);
  ASSERT_EQ(decls.size(), 11u);
  EXPECT_EQ(decls[6].kind, Declaration::Kind::channel_priority);
  EXPECT_EQ(decls[6].channel_priority->levels.size(), 3u);
  EXPECT_EQ(decls[7].kind, Declaration::Kind::function);
  EXPECT_TRUE(decls[7].function->parameters[0].by_reference);
}

TEST(Parser, SystemSection) {
  Diagnostics d;
  TypeNames types{"black_t"};
  auto decls = parse_declarations(text("const int k = 2;\nViking1 = Soldier(k);\n"
                                       "Black(const black_t t) = ColorBoxAbs(blck, bTurn, t);\n"
                                       "system Viking1, Black < Control;\n"
                                       "progress { k; }\ngantt { a: b -> 1; }",
                                       "/nta/system"),
                                  DeclarationContext::system, types, d);
  ASSERT_FALSE(d.has_errors()) << gotiga::models::test::errors_of(d);
  ASSERT_EQ(decls.size(), 6u);
  EXPECT_EQ(decls[1].instantiation->template_name, "Soldier");
  EXPECT_EQ(decls[2].instantiation->parameters.size(), 1u);
  EXPECT_EQ(decls[2].instantiation->arguments.size(), 3u);
  ASSERT_EQ(decls[3].system_line->levels.size(), 2u);
  EXPECT_EQ(decls[3].system_line->levels[0].size(), 2u);
  EXPECT_EQ(decls[3].system_line->levels[1][0].name, "Control");
  EXPECT_EQ(decls[4].verbatim->kind, "progress");
  EXPECT_EQ(decls[5].verbatim->text, "{ a: b -> 1; }");
}

TEST(Parser, Labels) {
  Diagnostics d;
  TypeNames types{"id_t"};
  auto sel = parse_select(text("i : int[0,3], j : id_t"), types, d);
  ASSERT_EQ(sel.size(), 2u);
  EXPECT_EQ(sel[1].type->name, "id_t");
  auto s1 = parse_sync(text("c[i+1]?"), types, d);
  ASSERT_TRUE(s1);
  EXPECT_EQ(s1->direction, '?');
  auto s2 = parse_sync(text("take !"), types, d);
  ASSERT_TRUE(s2);
  EXPECT_EQ(s2->direction, '!');
  auto u = parse_update(text("x = 0,\nid := pid, a[i] += 2, k++"), types, d);
  EXPECT_EQ(u.size(), 4u);
  auto g = parse_expression(text("x > k && id == pid imply not b or c"), types, d);
  ASSERT_TRUE(g);
  EXPECT_EQ(spelling(g->op), "imply");  // imply < or < and < not
  EXPECT_EQ(spelling(g->operands[1]->op), "||");
  EXPECT_FALSE(d.has_errors()) << gotiga::models::test::errors_of(d);
  Diagnostics bad;
  EXPECT_FALSE(parse_sync(text("c!!"), types, bad));
  EXPECT_TRUE(bad.has_errors());
}

TEST(Parser, PrecedenceOfWordOperators) {
  Diagnostics d;
  auto e = parse_expression(text("forall (i : int[0,2]) a[i] && b imply i == j"), {}, d);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->kind, ExprKind::quantifier);  // the body extends to the end
  EXPECT_EQ(spelling(e->operands[0]->op), "imply");
  auto t = parse_expression(text("a ? b : c = d"), {}, d);
  ASSERT_TRUE(t);
  EXPECT_EQ(t->kind, ExprKind::ternary);
  auto m = parse_expression(text("1 + 2 <? 3 * 4 < 5"), {}, d);
  ASSERT_TRUE(m);
  EXPECT_EQ(spelling(m->op), "<");
  EXPECT_EQ(spelling(m->operands[0]->op), "<?");
  EXPECT_FALSE(d.has_errors());
}

namespace {
QuerySyntax query(const std::string& q, Diagnostics& d) {
  return parse_query(text(q, "/nta/queries/query[1]/formula"), {}, d);
}
}  // namespace

TEST(Parser, QueryKinds) {
  Diagnostics d;
  EXPECT_EQ(query("E<> P.a", d).kind, QuerySyntaxKind::E_reach);
  EXPECT_EQ(query("A[] not deadlock", d).kind, QuerySyntaxKind::A_safety);
  EXPECT_EQ(query("E[] x", d).kind, QuerySyntaxKind::E_always);
  EXPECT_EQ(query("A<> Train(1).Cross", d).kind, QuerySyntaxKind::A_eventually);
  EXPECT_EQ(query("P(1).req --> P(1).wait", d).kind, QuerySyntaxKind::leads_to);
  EXPECT_EQ(query("control: A<> Main.goal and Main.x>=2", d).kind, QuerySyntaxKind::control_reach);
  EXPECT_EQ(query("control : A[] not Main.L4", d).kind, QuerySyntaxKind::control_safety);
  auto u = query("control: A[ forall (i:int[0,4]) not Plate(i).BAD U forall (i:int[0,4]) Plate(i).Safe ]", d);
  EXPECT_EQ(u.kind, QuerySyntaxKind::control_until);
  EXPECT_EQ(u.q->kind, ExprKind::quantifier);
  EXPECT_EQ(query("control: A[ not Main.L4 W Main.goal ]", d).kind, QuerySyntaxKind::control_weak_until);
  EXPECT_EQ(query("control: A[] (Foo.X or Foo.Z)", d).kind, QuerySyntaxKind::control_safety);
  EXPECT_FALSE(d.has_errors()) << gotiga::models::test::errors_of(d);
}

TEST(Parser, UnsupportedQueriesAreNamedNotMisread) {
  Diagnostics d;
  EXPECT_EQ(query("simulate 100 [<=100] {a, b}", d).refused_kind, "simulate");
  EXPECT_EQ(query("sup: x", d).refused_kind, "sup");
  EXPECT_EQ(query("Pr[<=10] (<> P.a)", d).refused_kind, "Pr");
  EXPECT_EQ(query("strategy S = control: A<> P.a", d).refused_kind, "strategy");
  auto under = query("E<> Marius.Done && time <= 60 under Travel // false", d);
  EXPECT_EQ(under.kind, QuerySyntaxKind::unsupported);
  EXPECT_NE(under.refused_kind.find("under"), std::string::npos);
  EXPECT_NE(query("A[ p U q ]", d).refused_kind.find("without control"), std::string::npos);
  EXPECT_NE(query("control: E<> p", d).refused_kind.find("control: E<>"), std::string::npos);
  EXPECT_FALSE(d.has_errors());
  Diagnostics bad;
  auto q = query("E<> (a &&", bad);
  EXPECT_TRUE(bad.has_errors());
  EXPECT_EQ(q.kind, QuerySyntaxKind::unsupported);
  EXPECT_TRUE(q.refused_kind.empty());
}
