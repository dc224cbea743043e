# An example GitHub Actions workflow for a project with its own mechanization as a strapbench kernel plugin
# (not run by this repository; the script it calls is, by examples_plugins). Copy to
# .github/workflows/strapbench-plugin-gate.yml: it installs strapbench from its repository, builds the
# project's plugin against it and fails the pull request when the plugin's errors grew past its committed
# baseline (ci/strapbench-baseline.json here; written once with the script's --update).
name: strapbench plugin gate
on: [pull_request]
jobs:
  gate:
    runs-on: ubuntu-latest
    container: debian:12
    steps:
      - uses: actions/checkout@v4
      - name: strapbench, installed
        run: |
          apt-get update -qq && apt-get install -y -qq git
          git clone --depth 1 https://example.org/strapbench.git ../strapbench   # your strapbench remote
          ../strapbench/scripts/setup.sh
          cmake -S ../strapbench -B ../sb-build -G Ninja -DCMAKE_BUILD_TYPE=Release -DSTRAPBENCH_BUILD_TESTS=OFF
          cmake --build ../sb-build -j "$(nproc)" --target strapbench && cmake --install ../sb-build --prefix /opt/sb
      - name: Accuracy gate of the plugin (blocks)
        run: GATE_JSON=gate-plugin.json ../strapbench/ci/examples/gate-plugin.sh /opt/sb . my_kernel_plugin ci/strapbench-baseline.json
