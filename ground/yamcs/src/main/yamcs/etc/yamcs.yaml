# Topspin ground segment (docs/ground.md): HTTP/web on 127.0.0.1:8090, one instance `topspin`.
services:
  - class: org.yamcs.http.HttpServer
    args:
      port: 8090
      address: 127.0.0.1

# data directory; make ground / the test pass an absolute one with -Dyamcs.dataDir (see
# tools/ground.sh), this is the default of `mvn yamcs:run`
dataDir: yamcs-data

instances:
  - topspin

secretKey: topspin-local-only-not-a-secret
