#include "app/console/command_worker.h"

namespace heed::app::console {

CommandWorker::CommandWorker(net::CommandClientOptions options) {
  auto c = net::CommandClient::create(options);
  if (c)
    client_ = std::move(*c);
  else
    error_ = QString::fromStdString(c.message());
}

CommandWorker::~CommandWorker() { stop(); }

void CommandWorker::shutdownLink() {
  if (client_) client_->shutdown();
}

void CommandWorker::start() {
  if (!client_) {
    emit failed(error_);
    return;
  }
  timer_ = new QTimer(this);
  timer_->setInterval(500);
  connect(timer_, &QTimer::timeout, this, [this] {
    if (client_) emit link(client_->link());
  });
  timer_->start();
}

void CommandWorker::stop() {
  if (timer_) timer_->stop();
  shutdownLink();
}

void CommandWorker::send(const QString& tag, const net::CommandBody& body) {
  if (!client_) {
    emit replied(tag, net::Reply::failure(0, net::ErrorCode::Unknown, "no command link"));
    return;
  }
  auto r = client_->send(body);
  if (!r) {
    emit replied(tag, net::Reply::failure(0, net::ErrorCode::Timeout, r.message()));
    return;
  }
  emit replied(tag, *r);
}

}  // namespace heed::app::console
