// vmsim: extern "C" entry points around an Embedded Coder C++ class interface ("Code interface
// packaging: C++ class"), for the `ert` task kind (docs/ert.md, "C++ class interface").
//
// A C++ model's methods have mangled names and its objects a size only the compiler knows, so the
// adapter does not call them directly. Instead one small C++ file compiled into the model's
// library (the generated code stays untouched) names them with these macros:
//
//   #include "model.h"
//   #include "vmsim_ert_bridge.h"
//   VMSIM_ERT_CLASS_NEW(model_new, model)
//   VMSIM_ERT_CLASS_METHOD(model_initialize, model, initialize)
//   VMSIM_ERT_CLASS_STEP_IO(model_step, model, step, ExtU_model_T, ExtY_model_T)
//   VMSIM_ERT_CLASS_METHOD(model_terminate, model, terminate)
//   VMSIM_ERT_CLASS_DELETE(model_delete, model)
//   VMSIM_ERT_SIZEOF(model_sizeof_ExtU, ExtU_model_T)
//
// and the model config names them like reusable C code (instance.create: model_new, step args
// [instance, inputs, outputs]).
#ifndef VMSIM_ERT_BRIDGE_H
#define VMSIM_ERT_BRIDGE_H

#include <cstddef>
#include <new>

/// void *fn(void): a new object of Class (null when out of memory).
#define VMSIM_ERT_CLASS_NEW(fn, Class) \
  extern "C" __attribute__((visibility("default"))) void* fn(void) { return new (std::nothrow) Class(); }

/// void fn(void *self): deletes the object.
#define VMSIM_ERT_CLASS_DELETE(fn, Class) \
  extern "C" __attribute__((visibility("default"))) void fn(void* self) { delete static_cast<Class*>(self); }

/// void fn(void *self): calls self->method() (initialize, step, step0 ..., terminate; static ones too).
#define VMSIM_ERT_CLASS_METHOD(fn, Class, method)                         \
  extern "C" __attribute__((visibility("default"))) void fn(void* self) { \
    static_cast<Class*>(self)->method();                                  \
  }

/// void fn(void *self, const void *u, void *y): setExternalInputs(u), method(), y = getExternalOutputs().
#define VMSIM_ERT_CLASS_STEP_IO(fn, Class, method, ExtU, ExtY)                                    \
  extern "C" __attribute__((visibility("default"))) void fn(void* self, const void* u, void* y) { \
    Class* object = static_cast<Class*>(self);                                                    \
    object->setExternalInputs(static_cast<const ExtU*>(u));                                       \
    object->method();                                                                             \
    *static_cast<ExtY*>(y) = object->getExternalOutputs();                                        \
  }

/// const size_t name = sizeof(Type): lets the adapter check a struct's field list (size_symbol).
#define VMSIM_ERT_SIZEOF(name, Type) \
  extern "C" __attribute__((visibility("default"))) const std::size_t name = sizeof(Type);

#endif  // VMSIM_ERT_BRIDGE_H
