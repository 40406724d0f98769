#include "solvers/settings.h"

#include <charconv>
#include <cmath>
#include <sstream>

#include "io/number_text.h"

namespace overtake::solvers {
namespace {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

}  // namespace

bool RejectSetting(std::string* why, std::string_view field, std::string_view expected, double got) {
  *why = std::string(field) + ": expected " + std::string(expected) + ", got " + io::NumberText(got);
  return false;
}

std::string SettingField::ValueText() const {
  return std::visit(Overloaded{[](double* x) { return io::NumberText(*x); },
                               [](int* x) { return std::to_string(*x); },
                               [](bool* x) { return std::string(*x ? "true" : "false"); },
                               [](const config::ErasedChoiceField& c) { return c.ValueText(); }},
                    target);
}

std::string_view SettingField::TypeName() const {
  return std::visit(Overloaded{[](double*) { return std::string_view("number"); },
                               [](int*) { return std::string_view("integer"); },
                               [](bool*) { return std::string_view("boolean"); },
                               [](const config::ErasedChoiceField&) { return std::string_view("choice"); }},
                    target);
}

void SettingField::Assign(std::string_view text, const std::string& key) const {
  auto fail = [&](const char* expected) {
    throw SettingsError(key + ": expected " + expected + ", got \"" + std::string(text) + "\"");
  };
  std::visit(Overloaded{[&](double* x) {
                          double value = 0.0;
                          auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
                          if (ec != std::errc() || end != text.data() + text.size() || std::isnan(value))
                            fail("a number");
                          *x = value;
                        },
                        [&](int* x) {
                          int value = 0;
                          auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
                          if (ec != std::errc() || end != text.data() + text.size()) fail("an integer");
                          *x = value;
                        },
                        [&](bool* x) {
                          if (text == "true") *x = true;
                          else if (text == "false") *x = false;
                          else fail("true or false");
                        },
                        [&](const config::ErasedChoiceField& c) {
                          try {
                            c.Assign(text, key);  // "key: expected one of a | b | c, got "text""
                          } catch (const config::ConfigError& e) {
                            throw SettingsError(e.what());
                          }
                        }},
             target);
}

void ApplySettings(const std::vector<SettingField>& fields, const SettingValues& values,
                   const std::string& prefix) {
  for (const auto& [name, text] : values) {
    const SettingField* field = nullptr;
    for (const SettingField& f : fields)
      if (f.name == name) field = &f;
    if (field == nullptr) {
      std::string known;
      for (const SettingField& f : fields) known += (known.empty() ? "" : ", ") + f.name;
      throw SettingsError(prefix + name + ": unknown setting (known: " + known + ")");
    }
    field->Assign(text, prefix + name);
  }
}

}  // namespace overtake::solvers
