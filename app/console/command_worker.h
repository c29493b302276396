#pragma once
// The console's command side, on its own thread: a CommandClient (DEALER, Lazy Pirate,
// heartbeats). send() slots run one command at a time and answer with replied(); a timer
// reports the link (up/down, round trip, clock offset) twice a second. A send waits on this
// thread only, never on the GUI's.
#include <QObject>
#include <QTimer>

#include <memory>

#include "net/command.h"
#include "net/transport/command_client.h"

namespace heed::app::console {

class CommandWorker : public QObject {
  Q_OBJECT

 public:
  // The client is made here (on the creating thread), so that shutdownLink() may be called
  // from there at any time.
  explicit CommandWorker(net::CommandClientOptions options);
  ~CommandWorker() override;
  // Thread-safe: ends the link; a send waiting now returns at once ("shut down").
  void shutdownLink();

 public slots:
  void start();
  void stop();
  // tag: the caller's name for this command (e.g. "LookForPerson", "SetTerm").
  void send(const QString& tag, const heed::net::CommandBody& body);

 signals:
  void replied(const QString& tag, const heed::net::Reply& reply);
  void link(const heed::net::LinkStatus& status);
  void failed(const QString& message);

 private:
  std::unique_ptr<net::CommandClient> client_;
  QString error_;
  QTimer* timer_ = nullptr;
};

}  // namespace heed::app::console

Q_DECLARE_METATYPE(heed::net::CommandBody)
Q_DECLARE_METATYPE(heed::net::Reply)
Q_DECLARE_METATYPE(heed::net::LinkStatus)
