// Printing terms for the interpreter: plan terms, text the parser reads back (SourceForm),
// capped error reports (PrintCap). to_string and the rest of Jason's printing are public
// (<teamd/term.h>).
#pragma once

#include <cstddef>
#include <string>

#include "terms/term.h"

namespace teamd {

// The inside of a plan term (terms/plan_term.h) without its braces: "@l +!g : c <- a; b".
void print_plan_parts(std::string& out, const Term& plan);

// While one of these lives (on this thread), printing writes text the parser reads back:
// strings escaped (\" \\ \n \t \r \b \f), if/while/for of plan bodies as statements.
// With `numbered_vars`, variables print as Name__N (Anon__N for unnamed ones), so that two
// variables of the same name stay apart when the text is parsed back (plan_from_term).
class SourceForm {
 public:
  explicit SourceForm(bool numbered_vars = false);
  ~SourceForm();
  SourceForm(const SourceForm&) = delete;
  SourceForm& operator=(const SourceForm&) = delete;

 private:
  bool previous_;
  bool previous_numbered_;
};

// While one of these lives (on this thread), print_term stops adding to a string that holds
// `max_bytes` already: a term that shares its parts (f(T, T) doubled 64 times) prints in time
// proportional to the text kept, not to its size (Term::size()). Error reports use it.
class PrintCap {
 public:
  explicit PrintCap(std::size_t max_bytes);
  ~PrintCap();
  PrintCap(const PrintCap&) = delete;
  PrintCap& operator=(const PrintCap&) = delete;
  bool cut() const;  // something was left out since this cap began

 private:
  std::size_t previous_;
};

}  // namespace teamd
