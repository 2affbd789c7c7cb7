#pragma once
// TypeName<T>(): the readable name of a port value type, used in error messages and in DOT.
// A plain struct names itself with `static constexpr const char* kTypeName`; fixed-size Eigen
// vectors are "Vector<N>", matrices "Matrix<R,C>"; anything else falls back to the demangled
// C++ name.
#include <Eigen/Core>
#include <string>
#include <type_traits>
#include <typeinfo>

namespace braver {

std::string Demangle(const char* mangled);

template <class T, class = void>
struct HasTypeName : std::false_type {};
template <class T>
struct HasTypeName<T, std::void_t<decltype(T::kTypeName)>> : std::true_type {};

template <class T>
struct TypeNameOf {
  static std::string Get() {
    if constexpr (HasTypeName<T>::value) {
      return T::kTypeName;
    } else {
      return Demangle(typeid(T).name());
    }
  }
};
template <>
struct TypeNameOf<double> {
  static std::string Get() { return "double"; }
};
template <>
struct TypeNameOf<bool> {
  static std::string Get() { return "bool"; }
};
template <int R, int C, int O, int MR, int MC>
struct TypeNameOf<Eigen::Matrix<double, R, C, O, MR, MC>> {
  static std::string Get() {
    if constexpr (C == 1) {
      return "Vector<" + std::to_string(R) + ">";
    } else {
      return "Matrix<" + std::to_string(R) + "," + std::to_string(C) + ">";
    }
  }
};

template <class T>
std::string TypeName() {
  return TypeNameOf<T>::Get();
}

}  // namespace braver
