#!/usr/bin/python3
"""The series bounds of kernels/include/strapbench/kernels/validity.hpp: for each truncated series, the
rotation per update x [rad] at which its error is 10% off its leading term (q(phi) 2nd/4th order: angle
error x^3/24, -x^5/1920; exp([phi x]) 1st-3rd order: Frobenius matrix error, leading term fitted at
x = 1e-3), and where the degree-20 Taylor series' first dropped term x^21/21! reaches 2^-53.
Run: /usr/bin/python3 kernels/validity.py"""
import numpy as np
from scipy.optimize import brentq
def rel(f, lead):
    return lambda x: abs(f(x)/lead(x) - 1) - 0.1
s2 = lambda x: 2*np.arctan2(x/2, 1 - x*x/8) - x
s4 = lambda x: 2*np.arctan2((0.5 - x*x/48)*x, 1 - x*x/8 + x**4/384) - x
print("series2", brentq(rel(s2, lambda x: x**3/24), 0.05, 3))
print("series4", brentq(rel(s4, lambda x: -x**5/1920), 0.05, 3))
def K(x): return np.array([[0,-x,0],[x,0,0],[0,0,0.]])
def expK(x):
    k=K(x); return np.eye(3)+np.sin(x)/x*k+(1-np.cos(x))/x**2*(k@k)
def approx(a,b,x):
    k=K(x); return np.eye(3)+a(x)*k+b(x)*(k@k)
err=lambda a,b: (lambda x: np.linalg.norm(approx(a,b,x)-expK(x)))
e1=err(lambda x:1.0, lambda x:0.0); e2=err(lambda x:1.0, lambda x:0.5); e3=err(lambda x:1-x*x/6, lambda x:0.5)
x=1e-3
for n,e in (("exp1",e1),("exp2",e2),("exp3",e3)):
    # leading term c x^p fitted at small x
    p=round(np.log(e(2e-3)/e(1e-3))/np.log(2)); c=e(1e-3)/1e-3**p
    print(n, p, c, brentq(lambda x: abs(e(x)/(c*x**p)-1)-0.1, 1e-3, 3))
import math
print("taylor20", brentq(lambda x: x**21/math.factorial(21) - 2**-53, 0.5, 3))
# Picard iteration of the attitude with n passes from q = 1 (fiter8: 14, fiter10: 16, fiter16: 18): remainder
# (x/2)^n/n! at 2^-53.
for n in (14, 16, 18):
    print("picard%d" % n, brentq(lambda x: (x/2)**n/math.factorial(n) - 2**-53, 0.1, 4))
