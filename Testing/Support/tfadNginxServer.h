#ifndef tfadNginxServer_h
#define tfadNginxServer_h

#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>

namespace tfad::test
{
/** \brief Debian's nginx on a loopback port, serving `folder`/www, for as long as it lives.
 *
 * One process (no master, no daemon), its configuration, logs and temporary folders in
 * `folder`. Beside the plain root it serves the same files under
 * - /single/: one range per request (max_ranges 1), as S3 answers;
 * - /norange/: no ranges at all (max_ranges 0);
 * - /slow/: at `slowRate` per connection (limit_rate, e.g. "12500000" for 100 Mbit/s);
 * - /slow-untyped/: the same without a Content-Type (nginx then frames each part of a
 *   multi-range answer without one: 67 bytes instead of 107);
 * - /private/: 403 for everything.
 * With `tls` it serves HTTPS only, under a certificate for 127.0.0.1 made for it by openssl
 * (Certificate(): the PEM file a client must trust).
 */
class NginxServer
{
public:
  NginxServer(const std::filesystem::path & folder, const std::string & nginx, const std::string & slowRate = "200k",
              bool tls = false)
    : m_Folder(folder)
    , m_Tls(tls)
  {
    if (nginx.empty() || !std::filesystem::exists(nginx))
    {
      throw std::runtime_error("nginx not found (scripts/setup.sh installs Debian's nginx)");
    }
    std::filesystem::create_directories(Root());
    if (tls)
    {
      MakeCertificate();
    }
    for (int attempt = 0; attempt < 5 && m_Process <= 0; ++attempt)
    {
      m_Port = FreePort();
      WriteConfig(slowRate);
      m_Process = ::fork();
      if (m_Process == 0)
      {
        const std::string prefix = m_Folder.string() + "/", config = (m_Folder / "nginx.conf").string(),
                          log = (m_Folder / "error.log").string();
        ::execl(nginx.c_str(), "nginx", "-p", prefix.c_str(), "-c", config.c_str(), "-e", log.c_str(), nullptr);
        ::_exit(127);
      }
      if (!WaitUntilListening())
      {
        Stop(); // the port was taken meanwhile, or nginx failed: try another port
      }
    }
    if (m_Process <= 0)
    {
      throw std::runtime_error("nginx did not start: see " + (m_Folder / "error.log").string());
    }
  }
  ~NginxServer() { Stop(); }
  NginxServer(const NginxServer &) = delete;
  NginxServer & operator=(const NginxServer &) = delete;

  /** The folder served. */
  std::filesystem::path Root() const { return m_Folder / "www"; }
  /** The URL of a file of Root() under `location` ("" or "single/", "norange/", "slow/", "private/"). */
  std::string Url(const std::string & name, const std::string & location = "") const
  {
    return (m_Tls ? "https" : "http") + std::string("://127.0.0.1:") + std::to_string(m_Port) + "/" + location + name;
  }
  /** With TLS: the server's self-signed certificate, the one authority a client must trust. */
  std::filesystem::path Certificate() const { return m_Folder / "certificate.pem"; }
  /** Stops the server at once (SIGTERM: open connections are dropped). */
  void Stop()
  {
    if (m_Process > 0)
    {
      ::kill(m_Process, SIGTERM);
      ::waitpid(m_Process, nullptr, 0);
      m_Process = -1;
    }
  }

private:
  static int FreePort()
  {
    const int   s = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t length = sizeof address;
    ::bind(s, reinterpret_cast<sockaddr *>(&address), sizeof address);
    ::getsockname(s, reinterpret_cast<sockaddr *>(&address), &length);
    ::close(s);
    return ntohs(address.sin_port);
  }

  void MakeCertificate() const
  {
    const std::string command = "openssl req -x509 -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -days 2 "
                                "-subj /CN=127.0.0.1 -addext subjectAltName=IP:127.0.0.1 -keyout " +
                                (m_Folder / "key.pem").string() + " -out " + Certificate().string() + " 2>" +
                                (m_Folder / "openssl.log").string();
    if (std::system(command.c_str()) != 0)
    {
      throw std::runtime_error("openssl could not make a certificate (scripts/setup.sh installs openssl): see " +
                               (m_Folder / "openssl.log").string());
    }
  }

  void WriteConfig(const std::string & slowRate) const
  {
    const std::string d = m_Folder.string(), www = Root().string() + "/";
    std::ofstream     out(m_Folder / "nginx.conf");
    out << "daemon off;\nmaster_process off;\nworker_processes 1;\npid " << d << "/nginx.pid;\n"
        << "events { worker_connections 64; }\n"
        << "http {\n  access_log " << d << "/access.log;\n"
        << "  client_body_temp_path " << d << "/body;\n  proxy_temp_path " << d << "/proxy;\n"
        << "  fastcgi_temp_path " << d << "/fastcgi;\n  uwsgi_temp_path " << d << "/uwsgi;\n"
        << "  scgi_temp_path " << d << "/scgi;\n  default_type application/octet-stream;\n"
        << "  server {\n    listen 127.0.0.1:" << m_Port << (m_Tls ? " ssl" : "") << ";\n    root " << www << ";\n";
    if (m_Tls)
    {
      out << "    ssl_certificate " << Certificate().string() << ";\n    ssl_certificate_key " << d << "/key.pem;\n";
    }
    out
        << "    location /single/ { alias " << www << "; max_ranges 1; }\n"
        << "    location /norange/ { alias " << www << "; max_ranges 0; }\n"
        << "    location /slow/ { alias " << www << "; limit_rate " << slowRate << "; }\n"
        << "    location /slow-untyped/ { alias " << www << "; limit_rate " << slowRate << "; default_type \"\"; }\n"
        << "    location /private/ { deny all; }\n  }\n}\n";
  }

  bool WaitUntilListening()
  {
    for (int tries = 0; tries < 100; ++tries)
    {
      if (::waitpid(m_Process, nullptr, WNOHANG) == m_Process)
      {
        m_Process = -1; // exited (and reaped)
        return false;
      }
      const int   s = ::socket(AF_INET, SOCK_STREAM, 0);
      sockaddr_in address{};
      address.sin_family = AF_INET;
      address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
      address.sin_port = htons(std::uint16_t(m_Port));
      const bool up = ::connect(s, reinterpret_cast<sockaddr *>(&address), sizeof address) == 0;
      ::close(s);
      if (up)
      {
        return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
  }

  std::filesystem::path m_Folder;
  bool                  m_Tls = false;
  int                   m_Port = 0;
  pid_t                 m_Process = -1;
};

} // namespace tfad::test

#endif
