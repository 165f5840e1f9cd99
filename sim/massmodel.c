/* massmodel.c - part masses from geometry and loads (REFERENCES Part B 5.5). */
#include "massmodel.h"

#include <math.h>

void sim_mass_wheel(double r, double w, double t, double rho, double phi, double hub_kg,
                    double n_grousers, double h_g, double t_g, double *mass, double *i_axle,
                    double *i_trans) {
  /* 5.5.1: m_w = rho t (2 pi r w + 2 phi pi r^2) + m_hub + n_g rho h_g t_g w */
  double m_rim = rho * t * 2.0 * M_PI * r * w;
  double m_disc = rho * t * 2.0 * phi * M_PI * r * r; /* both discs */
  double m_grouser = n_grousers * rho * h_g * t_g * w;
  *mass = m_rim + m_disc + hub_kg + m_grouser;
  /* rim and grousers as a thin ring at r (grousers at r + h_g/2), discs as thin discs,
   * hub as a point on the axle */
  double rg = r + 0.5 * h_g;
  *i_axle = m_rim * r * r + 0.5 * m_disc * r * r + m_grouser * rg * rg;
  *i_trans = m_rim * (0.5 * r * r + w * w / 12.0) + m_disc * (0.25 * r * r + 0.25 * w * w) +
             m_grouser * (0.5 * rg * rg + w * w / 12.0);
}

void sim_mass_link(double L, double arm, double F, double s, double rho, double sigma,
                   double t_min, double *mass, double *wall, double *i_trans) {
  /* 5.5.2: thin square tube, section modulus Z = (4/3) s^2 t, so t = 3 M / (4 s^2 sigma) */
  double m_b = F * arm;
  double t = 3.0 * m_b / (4.0 * s * s * sigma);
  if (t < t_min) t = t_min;
  *wall = t;
  *mass = rho * 4.0 * s * t * L;
  *i_trans = *mass * L * L / 12.0;
}

double sim_mass_actuator(double torque, double m0, double k_tau) { return m0 + torque / k_tau; }
