#pragma once
// A callback run by DDS itself when data arrive at a reader: a DDS listener, invoked on
// Cyclone's receive thread as the sample is delivered. Compared with a waitset it saves the
// hand-off to the application's thread, which is half of a round trip on loopback (ddsperf
// ping-pong: listener about half the waitset's round trip; docs/dds.md has the numbers).
//
// The callback runs on a DDS thread: it must be short, must not block on the application, and
// whatever it shares with other threads needs a lock. It may take from readers and write (our
// writers keep their history below Cyclone's throttling watermark, so a write does not wait
// for acknowledgements, which only this thread could process). An exception it throws must
// not unwind into Cyclone's C code: it goes to on_error instead.
// Destroying the DataListener detaches it, waiting for a call in progress to finish; so it
// must be destroyed before what the callback uses, and before the reader (declare it after).

#include <functional>
#include <string>

#include <dds/dds.h>

namespace tecs::dds {

class DataListener {
 public:
  //! Attaches on_data to reader (a dds_entity_t of a data reader). An exception on_data throws
  //! is given to on_error (its what()). Throws DdsError.
  DataListener(dds_entity_t reader, std::function<void()> on_data, std::function<void(const std::string&)> on_error);
  ~DataListener();
  DataListener(const DataListener&) = delete;
  DataListener& operator=(const DataListener&) = delete;

 private:
  static void invoke(dds_entity_t reader, void* self);
  dds_entity_t reader_;
  std::function<void()> on_data_;
  std::function<void(const std::string&)> on_error_;
};

}  // namespace tecs::dds
