// GroundDownlink file / UDP and UDP uplink of a run (downlink.hpp).
#include "downlink.hpp"

#include <arpa/inet.h>
#include <cerrno>
#include <cstring>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include "core.hpp"

namespace tsim
{

void parse_udp_spec(const std::string &opt, const std::string &spec, std::string &host, int &port)
{
    const auto bad = [&]() {
        return ConfigError(opt + " '" + spec +
                           "': expected udp:HOST:PORT (IPv4 address, port 1..65535)");
    };
    if (spec.rfind("udp:", 0) != 0)
        throw bad();
    const auto colon = spec.rfind(':');
    if (colon <= 4)
        throw bad();
    host = spec.substr(4, colon - 4);
    char *end = nullptr;
    const long p = std::strtol(spec.c_str() + colon + 1, &end, 10);
    in_addr a{};
    if (*end != '\0' || p < 1 || p > 65535 || inet_pton(AF_INET, host.c_str(), &a) != 1)
        throw bad();
    port = static_cast<int>(p);
}

static sockaddr_in make_addr(const std::string &host, int port)
{
    sockaddr_in sa{};
    sa.sin_family = AF_INET;
    sa.sin_port = htons(static_cast<uint16_t>(port));
    inet_pton(AF_INET, host.c_str(), &sa.sin_addr);
    return sa;
}

GroundDownlink::GroundDownlink(const std::string &out_dir, const std::string &udp_spec)
{
    const std::string p = out_dir + "/tm.bin";
    f_ = std::fopen(p.c_str(), "wb");
    if (!f_)
        throw ConfigError(p + ": cannot write: " + std::strerror(errno));
    if (udp_spec.empty())
        return;
    std::string host;
    int port = 0;
    parse_udp_spec("--downlink", udp_spec, host, port);
    sock_ = socket(AF_INET, SOCK_DGRAM, 0);
    const sockaddr_in sa = make_addr(host, port);
    if (sock_ < 0 || connect(sock_, reinterpret_cast<const sockaddr *>(&sa), sizeof sa) != 0)
        throw ConfigError("--downlink " + udp_spec + ": " + std::strerror(errno));
}

GroundDownlink::~GroundDownlink()
{
    if (f_)
        std::fclose(f_);
    if (sock_ >= 0)
        close(sock_);
}

void GroundDownlink::packet(const uint8_t *p, size_t n)
{
    packets_++;
    std::fwrite(p, 1, n, f_);
    if (sock_ >= 0 && send(sock_, p, n, 0) != static_cast<ssize_t>(n))
        udp_errors_++; // e.g. ECONNREFUSED while no ground listens: counted, the run goes on
}

GroundUplink::GroundUplink(const std::string &udp_spec)
{
    std::string host;
    int port = 0;
    parse_udp_spec("--uplink", udp_spec, host, port);
    sock_ = socket(AF_INET, SOCK_DGRAM, 0);
    const sockaddr_in sa = make_addr(host, port);
    if (sock_ < 0 || bind(sock_, reinterpret_cast<const sockaddr *>(&sa), sizeof sa) != 0)
        throw ConfigError("--uplink " + udp_spec + ": cannot bind: " + std::strerror(errno));
}

GroundUplink::~GroundUplink()
{
    if (sock_ >= 0)
        close(sock_);
}

std::vector<std::vector<uint8_t>> GroundUplink::poll()
{
    std::vector<std::vector<uint8_t>> out;
    uint8_t buf[2048];
    for (;;) {
        const ssize_t n = recv(sock_, buf, sizeof buf, MSG_DONTWAIT);
        if (n < 0)
            break;
        received_++;
        out.emplace_back(buf, buf + n);
    }
    return out;
}

} // namespace tsim
