// Benchmark (not a test) of `blue mass` on a 1,002,000-triangle binary STL sphere (UV sphere,
// r = 50 mm). Usage: bench_mass [--quick] [--runs N] [--file STL] [--blue PATH] [--write STL]
//   --quick   100,000 triangles
//   --runs N  best of N (default 3) for every line
//   --file    time this STL instead of the sphere (the stage lines need a sound closed mesh)
//   --blue    the blue executable timed as a whole process (default: this build's)
//   --write   only write the sphere to STL and exit (to time `blue mass` by hand)
//   --peer    a peer program run on the same file, its command line split at spaces with the STL's
//             path appended (e.g. --peer "/usr/bin/python3 /path/to/peer.py"; peers are kept outside
//             this repository); timed as a whole process, alternating run by run with `blue mass`
//             so that both see the same machine load; the speed-up is printed
// Lines:
//   stages            read_mesh, check_mesh with and without the self-intersection test,
//                     mesh_mass_properties, each alone (the profile of the command's path);
//   blue mass path    mass::mesh_file_mass(), the one function `blue mass FILE` calls per file
//                     (read, weld, check, weigh), in this process;
//   whole process     `blue mass FILE --quiet` (and with --no-self-intersections) spawned and
//                     waited for: what the user waits for, start-up, page faults and exit included.
// Wall time is the figure; CPU time (all threads) is printed beside it.
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "analysis/mass/mass_properties.hpp"
#include "analysis/mass/mesh_part.hpp"
#include "meshes/cgal/mesh_checks.hpp"
#include "meshes/io/read_mesh.hpp"
#include "meshes/io/write_stl.hpp"
#include "meshes/primitives/primitives.hpp"

extern char** environ;

using namespace blue;
using Clock = std::chrono::steady_clock;

namespace {
struct Timing {
  double wall = 1e300;  // best wall-clock time [s]
  double cpu = 0;       // CPU time of that run, all threads [s]
};

double process_cpu() { return double(std::clock()) / CLOCKS_PER_SEC; }

double children_cpu() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

Timing best_of(int runs, const std::function<void()>& f, double (*cpu_clock)() = process_cpu) {
  Timing best;
  for (int i = 0; i < runs; ++i) {
    const auto t0 = Clock::now();
    const double c0 = cpu_clock();
    f();
    const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
    if (wall < best.wall) best = {wall, cpu_clock() - c0};
  }
  return best;
}

// Runs `args` as a child process, stdout and stderr to /dev/null; returns its exit status.
int run(const std::vector<std::string>& args) {
  // (posix_spawnp: a peer may be named by its PATH name, e.g. python3)
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int e = posix_spawnp(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (e != 0) return -1;
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void line(const char* what, const Timing& t, const std::string& extra = {}) {
  std::printf("  %-44s %7.3f s wall %7.3f s cpu  %s\n", what, t.wall, t.cpu, extra.c_str());
}
}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  int runs = 3;
  std::string file, blue = BLUE_EXE, write, peer;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") quick = true;
    else if (a == "--runs" && i + 1 < argc) runs = std::max(1, std::atoi(argv[++i]));
    else if (a == "--file" && i + 1 < argc) file = argv[++i];
    else if (a == "--blue" && i + 1 < argc) blue = argv[++i];
    else if (a == "--write" && i + 1 < argc) write = argv[++i];
    else if (a == "--peer" && i + 1 < argc) peer = argv[++i];
    else {
      std::fprintf(stderr, "bench_mass: unknown argument '%s' (--quick, --runs N, --file STL, --blue PATH, --write STL, --peer CMD)\n", a.c_str());
      return 2;
    }
  }
  const int n = quick ? 318 : 1002;  // UV sphere: n^2 - 2n triangles
  std::filesystem::path path = file;
  bool temporary = false;
  if (file.empty()) {
    const meshes::TriangleMesh sphere = meshes::make_sphere(0.05, n);
    path = write.empty() ? std::filesystem::temp_directory_path() / "blue_bench_mass.stl" : std::filesystem::path(write);
    meshes::write_stl(path, sphere);
    if (!write.empty()) return 0;
    temporary = true;
  }
  const meshes::MeshFile probe = meshes::read_mesh(path.string());
  std::printf("bench_mass: %s, %zu triangles (%.1f MB), best of %d; %s\n", path.string().c_str(), probe.info.triangles,
              double(std::filesystem::file_size(path)) / 1e6, runs, blue.c_str());

  // Stages, each alone.
  meshes::MeshFile f;
  meshes::MeshCheck c, c_nosi;
  mass::MassProperties mp;
  const Timing t_read = best_of(runs, [&] { f = meshes::read_mesh(path.string()); });
  const Timing t_check = best_of(runs, [&] { c = meshes::check_mesh(f.mesh, true); });
  const Timing t_check_nosi = best_of(runs, [&] { c_nosi = meshes::check_mesh(f.mesh, false); });
  const Timing t_mass = best_of(runs, [&] { mp = mass::mesh_mass_properties(f.mesh, 1240); });
  std::printf("stages (the profile of the command's path):\n");
  line("read_mesh (binary STL, weld as read)", t_read, std::to_string(f.mesh.vertex_count()) + " vertices");
  line("check_mesh, with self-intersections", t_check,
       "ok=" + std::to_string(int(c.ok())) + ", " + std::to_string(c.self_intersecting_pairs) + " intersecting pairs");
  line("check_mesh, no self-intersections", t_check_nosi);
  char v[160];
  std::snprintf(v, sizeof v, "V = %.9e m^3", mp.volume);
  line("mesh_mass_properties", t_mass, v);

  // The command's own function, in process.
  mass::MeshPartOptions o;
  o.density = 1240;
  mass::MeshPartOptions o_nosi = o;
  o_nosi.check_self_intersections = false;
  mass::MeshFileMass r;
  const Timing t_path = best_of(runs, [&] { r = mass::mesh_file_mass(path.string(), {}, o); });
  const Timing t_path_nosi = best_of(runs, [&] { r = mass::mesh_file_mass(path.string(), {}, o_nosi); });
  std::printf("blue mass path (mass::mesh_file_mass, in this process):\n");
  std::snprintf(v, sizeof v, "mass %.12e kg", r.part.mp.mass);
  line("with self-intersections", t_path, v);
  line("no self-intersections", t_path_nosi);

  // The whole process (and the peer's, alternating run by run: the same machine load for both).
  std::vector<std::string> peer_argv;
  for (std::size_t b = 0; b < peer.size();) {
    const std::size_t e = std::min(peer.find(' ', b), peer.size());
    if (e > b) peer_argv.push_back(peer.substr(b, e - b));
    b = e + 1;
  }
  if (!peer_argv.empty()) peer_argv.push_back(path.string());
  int status = 0, status_nosi = 0, status_peer = 0;
  Timing t_proc, t_proc_nosi, t_peer;
  auto keep_best = [](Timing& best, const Timing& t) { if (t.wall < best.wall) best = t; };
  for (int i = 0; i < runs; ++i) {
    keep_best(t_proc, best_of(1, [&] { status = run({blue, "mass", path.string(), "--quiet"}); }, children_cpu));
    keep_best(t_proc_nosi, best_of(1, [&] {
                status_nosi = run({blue, "mass", path.string(), "--quiet", "--no-self-intersections"});
              }, children_cpu));
    if (!peer_argv.empty()) keep_best(t_peer, best_of(1, [&] { status_peer = run(peer_argv); }, children_cpu));
  }
  std::printf("whole process (blue mass FILE --quiet):\n");
  line("with self-intersections", t_proc, "exit " + std::to_string(status));
  line("--no-self-intersections", t_proc_nosi, "exit " + std::to_string(status_nosi));
  if (!peer_argv.empty()) {
    std::printf("peer (%s FILE), alternating with blue:\n", peer.c_str());
    line("whole process", t_peer, "exit " + std::to_string(status_peer));
    if (status_peer != 0)
      std::printf("  the peer failed (exit %d; run it by hand to see why): its time is not a measurement\n", status_peer);
    else std::printf("  speed-up of blue mass (with self-intersections) over the peer: %.2fx wall, %.2fx cpu\n",
                t_peer.wall / t_proc.wall, t_peer.cpu / t_proc.cpu);
  }
  std::printf("goals (issues 17 and 28): whole process with self-intersections < 0.7 s, and >= 10x a numpy peer\n");
  if (temporary) std::filesystem::remove(path);
  return 0;
}
