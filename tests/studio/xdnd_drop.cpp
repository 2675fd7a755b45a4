// A drop through XDND (version 5, text/uri-list), as a file manager sends it: enter, position,
// wait for the target's status, drop, answer its selection request, wait for finished. Apart
// from the test because Xlib's macros (Success, None, Bool) break Eigen and GoogleTest.
#include "xdnd_drop.hpp"

#include <X11/Xatom.h>
#include <X11/Xlib.h>
#include <sys/select.h>

#include <chrono>
#include <functional>

namespace inbetween::studio::test {

std::string xdnd_drop(const std::string& display, unsigned long target, int x, int y, const std::string& uri_list) {
  Display* dpy = XOpenDisplay(display.c_str());
  if (!dpy) return "cannot open display " + display;
  const Window root = DefaultRootWindow(dpy);
  const Window source = XCreateSimpleWindow(dpy, root, 0, 0, 1, 1, 0, 0, 0);
  auto atom = [&](const char* name) { return XInternAtom(dpy, name, False); };
  const Atom enter = atom("XdndEnter"), position = atom("XdndPosition"), status = atom("XdndStatus"), drop = atom("XdndDrop"),
             finished = atom("XdndFinished"), selection = atom("XdndSelection"), copy = atom("XdndActionCopy"),
             uri = atom("text/uri-list");
  XSetSelectionOwner(dpy, selection, source, CurrentTime);
  auto send = [&](Atom type, long l1, long l2, long l3, long l4) {
    XEvent e{};
    e.xclient.type = ClientMessage;
    e.xclient.display = dpy;
    e.xclient.window = target;
    e.xclient.message_type = type;
    e.xclient.format = 32;
    e.xclient.data.l[0] = static_cast<long>(source);
    e.xclient.data.l[1] = l1, e.xclient.data.l[2] = l2, e.xclient.data.l[3] = l3, e.xclient.data.l[4] = l4;
    XSendEvent(dpy, target, False, NoEventMask, &e);
    XFlush(dpy);
  };
  // Waits for an event `wanted` accepts, answering the selection request on the way.
  auto wait = [&](const std::function<bool(const XEvent&)>& wanted) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (std::chrono::steady_clock::now() < until) {
      while (XPending(dpy)) {
        XEvent e;
        XNextEvent(dpy, &e);
        if (e.type == SelectionRequest) {
          const XSelectionRequestEvent& r = e.xselectionrequest;
          XEvent reply{};
          reply.xselection.type = SelectionNotify;
          reply.xselection.requestor = r.requestor;
          reply.xselection.selection = r.selection;
          reply.xselection.target = r.target;
          reply.xselection.time = r.time;
          reply.xselection.property = None;
          if (r.target == uri) {
            XChangeProperty(dpy, r.requestor, r.property, uri, 8, PropModeReplace,
                            reinterpret_cast<const unsigned char*>(uri_list.data()), static_cast<int>(uri_list.size()));
            reply.xselection.property = r.property;
          }
          XSendEvent(dpy, r.requestor, False, NoEventMask, &reply);
          XFlush(dpy);
        }
        if (wanted(e)) return true;
      }
      fd_set fds;
      FD_ZERO(&fds);
      FD_SET(ConnectionNumber(dpy), &fds);
      timeval tv{0, 50000};
      select(ConnectionNumber(dpy) + 1, &fds, nullptr, nullptr, &tv);
    }
    return false;
  };
  std::string problem;
  send(enter, 5L << 24, static_cast<long>(uri), None, None);
  send(position, 0, (static_cast<long>(x) << 16) | y, CurrentTime, static_cast<long>(copy));
  bool accepted = false;
  if (!wait([&](const XEvent& e) {
        if (e.type != ClientMessage || e.xclient.message_type != status) return false;
        accepted = e.xclient.data.l[1] & 1;
        return true;
      }))
    problem = "no XdndStatus from the studio window";
  else if (!accepted)
    problem = "the studio window refused the drop (XdndStatus without accept)";
  if (problem.empty()) {
    send(drop, 0, CurrentTime, 0, 0);
    if (!wait([&](const XEvent& e) { return e.type == ClientMessage && e.xclient.message_type == finished; }))
      problem = "no XdndFinished after the drop";
  }
  XDestroyWindow(dpy, source);
  XCloseDisplay(dpy);
  return problem;
}

}  // namespace inbetween::studio::test
