#!/usr/bin/python3
# Written by stitchsim: draws calibration.png from calibration_fit.csv (paths relative to this script)
import csv, os, sys
here = os.path.dirname(os.path.abspath(__file__))
import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt
rows = [r for r in csv.reader(l for l in open(os.path.join(here, 'calibration_fit.csv')) if not l.startswith('#'))]
head, data = rows[0], rows[1:]
def col(name):
    if name not in head: sys.exit('column ' + name + ' not in the CSV')
    k = head.index(name)
    return [float(r[k]) if r[k] != '' else float('nan') for r in data]
fig, ax = plt.subplots(figsize=(7, 4.5), dpi=110)
x = col('displacement_mm')
ax.plot(x, col('data_N'), 'o', label='data', markersize=3)
ax.plot(x, col('fit_N'), '-', label='simulation, fitted', markersize=3)
ax.set_xlabel('penetration d [mm]')
ax.set_ylabel('force on the needle [N]')
ax.set_title('damage parameters fitted to synthetic_eps1_gf316_noise0.5.csv')
ax.grid(True, alpha=0.3)
ax.legend()
fig.tight_layout()
fig.savefig(os.path.join(here, 'calibration.png'))
