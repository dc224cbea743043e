"""numpy and strapbench read each other's .npy files (io/tests/numpy_interop_test.cpp runs this).

  numpy_interop.py load FILE.npy BITS.txt   numpy.load(FILE) must hold exactly the 64-bit patterns in BITS
  numpy_interop.py save DIR                 writes DIR/imu.npy (numpy.save), DIR/imu_bits.txt, and
                                            DIR/fortran.npy (the same array in Fortran order)
"""
import sys

import numpy as np


def main():
    if sys.argv[1] == "load":
        a = np.load(sys.argv[2])
        want = np.loadtxt(sys.argv[3], dtype=np.uint64, ndmin=2)
        if a.dtype != np.float64 or a.shape != want.shape:
            print(f"dtype {a.dtype}, shape {a.shape}; expected float64 {want.shape}")
            return 1
        bad = np.argwhere(a.view(np.uint64) != want)
        if bad.size:
            print(f"{len(bad)} values differ, first at {bad[0]}")
            return 1
        return 0
    d = sys.argv[2]
    rows = 1000
    a = np.zeros((rows, 7))
    a[:, 0] = 0.001 * np.arange(1, rows + 1)
    a[:, 1] = 1e-6 * np.sin(np.arange(rows))
    a[:, 2] = 5e-324  # the smallest subnormal
    a[:, 3] = -0.0
    a[:, 4] = 0.1
    a[:, 5] = 1.0 / 3.0
    a[:, 6] = -9.80665e-3
    np.save(f"{d}/imu.npy", a)
    np.savetxt(f"{d}/imu_bits.txt", a.view(np.uint64), fmt="%d")
    np.save(f"{d}/fortran.npy", np.asfortranarray(a))
    return 0


if __name__ == "__main__":
    sys.exit(main())
