#!/usr/bin/python3
# Written by stitchsim: draws convergence_capstan.png from convergence_capstan.csv (paths relative to this script)
import csv, os, sys
here = os.path.dirname(os.path.abspath(__file__))
import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt
rows = [r for r in csv.reader(l for l in open(os.path.join(here, 'convergence_capstan.csv')) if not l.startswith('#'))]
head, data = rows[0], rows[1:]
def col(name):
    if name not in head: sys.exit('column ' + name + ' not in the CSV')
    k = head.index(name)
    return [float(r[k]) if r[k] != '' else float('nan') for r in data]
fig, ax = plt.subplots(figsize=(7, 4.5), dpi=110)
x = col('log10_element_mm')
ax.plot(x, col('log10_error'), 'o-', label='ratio T_high/T_low vs exp(mu alpha)', markersize=3)
ax.plot(x, col('log10_derived_error'), '--', label='derived: exp((alpha/b) asinh(mu sin b)) vs exp(mu alpha)', markersize=3)
ax.plot(x, col('log10_distribution_error'), 's-', label='max over the wrap of T(theta) vs T_low exp(mu theta)', markersize=3)
ax.set_xlabel('log10 element length [mm]')
ax.set_ylabel('log10 relative error')
ax.set_title('capstan ratio and T(theta) error against element length')
ax.grid(True, alpha=0.3)
ax.legend()
fig.tight_layout()
fig.savefig(os.path.join(here, 'convergence_capstan.png'))
