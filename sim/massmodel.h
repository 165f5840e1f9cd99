/* massmodel.h - part mass models that follow geometry (REFERENCES Part B 5.5). */
#ifndef ROVERLAB_SIM_MASSMODEL_H
#define ROVERLAB_SIM_MASSMODEL_H

/* wheel: thin shell rim (2 pi r w) plus two side discs of solidity phi (2 phi pi r^2), both of
 * skin thickness t and density rho, plus a hub and n grousers of height h_g, thickness t_g
 * spanning the width. Writes mass [kg] and principal inertia about the axle and a transverse
 * axis [kg m^2]. */
void sim_mass_wheel(double r, double w, double t, double rho, double phi, double hub_kg,
                    double n_grousers, double h_g, double t_g, double *mass, double *i_axle,
                    double *i_trans);

/* link: hollow square tube of side s [m], length L [m], carrying a load F [N] at a moment arm
 * `arm` [m]; wall t = max(t_min, 3 F arm / (4 s^2 sigma)); mass = rho 4 s t L. Also writes
 * the wall thickness [m] and the slender-rod transverse inertia m L^2/12 [kg m^2]. */
void sim_mass_link(double L, double arm, double F, double s, double rho, double sigma,
                   double t_min, double *mass, double *wall, double *i_trans);

/* actuator: m = m0 + torque / k_tau, torque [N m], k_tau [N m/kg]. */
double sim_mass_actuator(double torque, double m0, double k_tau);

#endif
