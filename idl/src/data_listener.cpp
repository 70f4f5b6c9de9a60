#include "tecs/dds/data_listener.hpp"

#include "tecs/dds/dds_error.hpp"

#include <exception>

namespace tecs::dds {

DataListener::DataListener(dds_entity_t reader, std::function<void()> on_data, std::function<void(const std::string&)> on_error)
    : reader_(reader), on_data_(std::move(on_data)), on_error_(std::move(on_error)) {
  dds_listener_t* listener = dds_create_listener(this);
  dds_lset_data_available(listener, &DataListener::invoke);
  const dds_return_t rc = dds_set_listener(reader_, listener);
  dds_delete_listener(listener);  // dds_set_listener copied it
  check(rc, "dds_set_listener (data available)");
}

DataListener::~DataListener() {
  // Blocks until a callback in progress has returned; none starts after.
  dds_set_listener(reader_, nullptr);
}

void DataListener::invoke(dds_entity_t, void* self) {
  auto* me = static_cast<DataListener*>(self);
  try {
    me->on_data_();
  } catch (const std::exception& e) {
    me->on_error_(e.what());
  } catch (...) {
    me->on_error_("an exception that is not a std::exception");
  }
}

}  // namespace tecs::dds
