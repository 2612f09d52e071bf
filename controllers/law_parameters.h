#pragma once
// A controller kind's own parameters, held by ControllerSetup without it naming
// them: each kind reads and writes its own type (ImSmcOptions, SkyhookOptions,
// ...), one value of each type. ControllerSetup keeps two of these: the hand
// values (the law as designed, or as --smc sets it) and the tuned ones (what a
// TunedPart's GA, or its file, gives).
//
// Values are copies (std::any): a copied setup never shares a value with its
// source, so a trial setup can be changed freely.

#include <any>
#include <map>
#include <typeindex>
#include <typeinfo>

namespace elevsim {

class LawParameters {
 public:
  // the value of type T; T{} when none is set
  template <class T>
  const T& get() const {
    if (const T* v = find<T>()) return *v;
    static const T kDefault{};
    return kDefault;
  }
  // the value of type T, set to T{} first when none is
  template <class T>
  T& at() {
    std::any& a = values_[std::type_index(typeid(T))];
    if (!a.has_value()) a = T{};
    return std::any_cast<T&>(a);
  }
  // the value of type T, or null when none is set
  template <class T>
  const T* find() const {
    const auto it = values_.find(std::type_index(typeid(T)));
    return it == values_.end() ? nullptr : std::any_cast<T>(&it->second);
  }
  template <class T>
  void set(T value) {
    values_[std::type_index(typeid(T))] = std::move(value);
  }

 private:
  std::map<std::type_index, std::any> values_;
};

}  // namespace elevsim
