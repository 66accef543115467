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

// A UDP socket connected to (downlink) or bound at (uplink) the option's address.
static int open_udp(const std::string &opt, const std::string &spec, bool bind_it)
{
    std::string host;
    int port = 0;
    parse_udp_spec(opt, spec, host, port);
    sockaddr_in sa{};
    sa.sin_family = AF_INET;
    sa.sin_port = htons(static_cast<uint16_t>(port));
    inet_pton(AF_INET, host.c_str(), &sa.sin_addr);
    const int fd = socket(AF_INET, SOCK_DGRAM, 0);
    const auto *a = reinterpret_cast<const sockaddr *>(&sa);
    if (fd < 0 || (bind_it ? bind(fd, a, sizeof sa) : connect(fd, a, sizeof sa)) != 0) {
        const std::string why = std::strerror(errno);
        if (fd >= 0)
            close(fd);
        throw ConfigError(opt + " " + spec + (bind_it ? ": cannot bind: " : ": ") + why);
    }
    return fd;
}

GroundDownlink::GroundDownlink(const std::string &out_dir, const std::string &udp_spec)
{
    const std::string p = out_dir + "/tm.bin";
    f_ = std::fopen(p.c_str(), "wb");
    if (!f_)
        throw ConfigError(p + ": cannot write: " + std::strerror(errno));
    if (!udp_spec.empty())
        sock_ = open_udp("--downlink", udp_spec, false);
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
    : sock_(open_udp("--uplink", udp_spec, true))
{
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
