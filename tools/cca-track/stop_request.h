#pragma once
// Ctrl-C and SIGTERM as a request to stop: the tracker finishes the frame it
// is on, writes every output with the rows so far, and exits 0. Installed
// only for runs with a live source (a camera or network stream, which has no
// end of its own); on files the signals keep their usual effect.

namespace face::tools {

class StopRequest {
 public:
  // Installs the handlers for SIGINT and SIGTERM until destruction.
  StopRequest();
  ~StopRequest();
  StopRequest(const StopRequest&) = delete;
  StopRequest& operator=(const StopRequest&) = delete;

  static bool requested();
};

}  // namespace face::tools
