#pragma once
// A callback run by DDS itself when data arrive at a reader: a DDS listener, invoked on
// Cyclone's receive thread as the sample is delivered. Compared with a waitset it saves the
// hand-off to the application's thread, which is half of a round trip on loopback (ddsperf
// ping-pong: listener about half the waitset's round trip; docs/dds.md has the numbers).
//
// The callback runs on a DDS thread: it must be short, must not block on the application, and
// whatever it shares with other threads needs a lock. It may take from readers and write.
// Destroying the DataListener detaches it, waiting for a call in progress to finish; so it
// must be destroyed before what the callback uses, and before the reader (declare it after).

#include <functional>

#include <dds/dds.h>

namespace tecs::dds {

class DataListener {
 public:
  //! Attaches on_data to reader (a dds_entity_t of a data reader). Throws DdsError.
  DataListener(dds_entity_t reader, std::function<void()> on_data);
  ~DataListener();
  DataListener(const DataListener&) = delete;
  DataListener& operator=(const DataListener&) = delete;

 private:
  static void invoke(dds_entity_t reader, void* self);
  dds_entity_t reader_;
  std::function<void()> on_data_;
};

}  // namespace tecs::dds
