# Generated code: do not edit by hand.
# Derivation: derivation/chain.py
# Regenerate: casadock regenerate --links 10 --configuration retraction
# SymPy 1.14.0; for CasADi 3.8
# Derivation inputs sha256: 2dc20d132c2bbfeb823d0695c7bdf7de883c603e64b197f8519f38d6b5251385
"""
Tug + 10-link probe + debris, retraction configuration (see derivation/chain.py).

Each builder returns a casadi.Function with named inputs and outputs.
q = (x_tug [m], y_tug [m], theta_tug [rad], phi_1 [rad], phi_2 [rad], phi_3 [rad], phi_4 [rad], phi_5 [rad], phi_6 [rad], phi_7 [rad], phi_8 [rad], phi_9 [rad], phi_10 [rad], length [m])
p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
"""

import casadi as ca

CONFIGURATION = 'retraction'
LINKS = 10
COORDINATES = (('x_tug', 'm'), ('y_tug', 'm'), ('theta_tug', 'rad'), ('phi_1', 'rad'), ('phi_2', 'rad'), ('phi_3', 'rad'), ('phi_4', 'rad'), ('phi_5', 'rad'), ('phi_6', 'rad'), ('phi_7', 'rad'), ('phi_8', 'rad'), ('phi_9', 'rad'), ('phi_10', 'rad'), ('length', 'm'))
PARAMETERS = (('tug.mass', 'kg'), ('tug.inertia', 'kg m^2'), ('tug.probe_offset', 'm'), ('probe.length', 'm'), ('probe.bending_stiffness', 'N m^2'), ('probe.mass_per_length', 'kg/m'), ('probe.joint_damping', 'N m^2 s'), ('debris.mass', 'kg'), ('debris.inertia', 'kg m^2'), ('nozzle.exit_radius', 'm'), ('nozzle.throat_radius', 'm'), ('nozzle.exit_distance', 'm'), ('nozzle.throat_distance', 'm'), ('contact.stiffness', 'N/m'), ('contact.damping', 'N s/m'), ('contact.friction', '1'), ('contact.friction_velocity', 'm/s'), ('contact.tip_radius', 'm'))
INPUTS_SHA256 = '2dc20d132c2bbfeb823d0695c7bdf7de883c603e64b197f8519f38d6b5251385'
FUNCTIONS = ('mass_matrix', 'forces', 'energy', 'momentum', 'mass_properties', 'tip', 'joint_moments', 'mid_point')


def mass_matrix():
    """
    Mass matrix M(q, p) of M q'' = F [kg, kg m, kg m^2].

    q = (x_tug [m], y_tug [m], theta_tug [rad], phi_1 [rad], phi_2 [rad], phi_3 [rad], phi_4 [rad], phi_5 [rad], phi_6 [rad], phi_7 [rad], phi_8 [rad], phi_9 [rad], phi_10 [rad], length [m])
    p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
    """
    q = ca.SX.sym("q", 14)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, phi_4, phi_5, phi_6, phi_7, phi_8, phi_9, phi_10, length = ca.vertsplit(q)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = l_probe - length
    w1 = m_debris + m_tug + length*mu + mu*w0
    w2 = a_root*m_debris + a_root*length*mu + a_root*mu*w0
    w3 = -w2*ca.sin(theta_tug)
    w4 = (1/10)*length*m_debris
    w5 = length**2
    w6 = w4 + (19/200)*mu*w5
    w7 = ca.sin(phi_1)
    w8 = -w6*w7
    w9 = w4 + (17/200)*mu*w5
    w10 = ca.sin(phi_2)
    w11 = -w9*w10
    w12 = w4 + (3/40)*mu*w5
    w13 = ca.sin(phi_3)
    w14 = -w12*w13
    w15 = w4 + (13/200)*mu*w5
    w16 = ca.sin(phi_4)
    w17 = -w15*w16
    w18 = w4 + (11/200)*mu*w5
    w19 = ca.sin(phi_5)
    w20 = -w18*w19
    w21 = w4 + (9/200)*mu*w5
    w22 = ca.sin(phi_6)
    w23 = -w21*w22
    w24 = w4 + (7/200)*mu*w5
    w25 = ca.sin(phi_7)
    w26 = -w24*w25
    w27 = w4 + (1/40)*mu*w5
    w28 = ca.sin(phi_8)
    w29 = -w27*w28
    w30 = w4 + (3/200)*mu*w5
    w31 = ca.sin(phi_9)
    w32 = -w30*w31
    w33 = d_throat*m_debris + w4 + (1/200)*mu*w5
    w34 = ca.sin(phi_10)
    w35 = -w33*w34
    w36 = (1/10)*m_debris
    w37 = ca.cos(phi_8)
    w38 = (1/200)*length*mu
    w39 = ca.cos(phi_10)
    w40 = ca.cos(phi_3)
    w41 = (3/200)*length*mu
    w42 = ca.cos(phi_9)
    w43 = ca.cos(phi_7)
    w44 = ca.cos(phi_6)
    w45 = ca.cos(phi_5)
    w46 = ca.cos(phi_4)
    w47 = ca.cos(phi_2)
    w48 = ca.cos(phi_1)
    w49 = (w36 + (1/40)*length*mu)*w37 + (w36 + w38)*w39 + (w36 + (3/40)*length*mu)*w40 + (w36 + w41)*w42 + (w36 + (7/200)*length*mu)*w43 + (w36 + (9/200)*length*mu)*w44 + (w36 + (11/200)*length*mu)*w45 + (w36 + (13/200)*length*mu)*w46 + (w36 + (17/200)*length*mu)*w47 + (w36 + (19/200)*length*mu)*w48
    w50 = w2*ca.cos(theta_tug)
    w51 = w6*w48
    w52 = w9*w47
    w53 = w12*w40
    w54 = w15*w46
    w55 = w18*w45
    w56 = w21*w44
    w57 = w24*w43
    w58 = w27*w37
    w59 = w30*w42
    w60 = w33*w39
    w61 = -(1/10)*m_debris
    w62 = -(w61 - (19/200)*length*mu)*w7 - (w61 - (17/200)*length*mu)*w10 - (w61 - (13/200)*length*mu)*w16 - (w61 - (11/200)*length*mu)*w19 - (w61 - (9/200)*length*mu)*w22 - (w61 - (7/200)*length*mu)*w25 - (w61 - (3/40)*length*mu)*w13 - (w61 - (3/200)*length*mu)*w31 - (w61 - (1/40)*length*mu)*w28 - (w61 - (1/200)*length*mu)*w34
    w63 = a_root**2
    w64 = (1/10)*a_root*length*m_debris
    w65 = -theta_tug
    w66 = phi_1 + w65
    w67 = (w64 + (19/200)*a_root*mu*w5)*ca.cos(w66)
    w68 = phi_2 + w65
    w69 = (w64 + (17/200)*a_root*mu*w5)*ca.cos(w68)
    w70 = phi_3 + w65
    w71 = (w64 + (3/40)*a_root*mu*w5)*ca.cos(w70)
    w72 = phi_4 + w65
    w73 = (w64 + (13/200)*a_root*mu*w5)*ca.cos(w72)
    w74 = phi_5 + w65
    w75 = (w64 + (11/200)*a_root*mu*w5)*ca.cos(w74)
    w76 = phi_6 + w65
    w77 = (w64 + (9/200)*a_root*mu*w5)*ca.cos(w76)
    w78 = phi_7 + w65
    w79 = (w64 + (7/200)*a_root*mu*w5)*ca.cos(w78)
    w80 = phi_8 + w65
    w81 = (w64 + (1/40)*a_root*mu*w5)*ca.cos(w80)
    w82 = phi_9 + w65
    w83 = (w64 + (3/200)*a_root*mu*w5)*ca.cos(w82)
    w84 = phi_10 + w65
    w85 = (a_root*d_throat*m_debris + w64 + (1/200)*a_root*mu*w5)*ca.cos(w84)
    w86 = (1/10)*a_root*m_debris
    w87 = (w86 + (1/40)*a_root*length*mu)*ca.sin(w80) + (w86 + (1/200)*a_root*length*mu)*ca.sin(w84) + (w86 + (3/40)*a_root*length*mu)*ca.sin(w70) + (w86 + (3/200)*a_root*length*mu)*ca.sin(w82) + (w86 + (7/200)*a_root*length*mu)*ca.sin(w78) + (w86 + (9/200)*a_root*length*mu)*ca.sin(w76) + (w86 + (11/200)*a_root*length*mu)*ca.sin(w74) + (w86 + (13/200)*a_root*length*mu)*ca.sin(w72) + (w86 + (17/200)*a_root*length*mu)*ca.sin(w68) + (w86 + (19/200)*a_root*length*mu)*ca.sin(w66)
    w88 = (1/100)*m_debris*w5
    w89 = length**3
    w90 = -phi_2
    w91 = phi_1 + w90
    w92 = ca.cos(w91)
    w93 = (w88 + (17/2000)*mu*w89)*w92
    w94 = w88 + (3/400)*mu*w89
    w95 = -phi_3
    w96 = phi_1 + w95
    w97 = ca.cos(w96)
    w98 = w94*w97
    w99 = w88 + (13/2000)*mu*w89
    w100 = -phi_4
    w101 = phi_1 + w100
    w102 = ca.cos(w101)
    w103 = w99*w102
    w104 = w88 + (11/2000)*mu*w89
    w105 = -phi_5
    w106 = phi_1 + w105
    w107 = ca.cos(w106)
    w108 = w104*w107
    w109 = w88 + (9/2000)*mu*w89
    w110 = -phi_6
    w111 = phi_1 + w110
    w112 = ca.cos(w111)
    w113 = w109*w112
    w114 = w88 + (7/2000)*mu*w89
    w115 = -phi_7
    w116 = phi_1 + w115
    w117 = ca.cos(w116)
    w118 = w114*w117
    w119 = w88 + (1/400)*mu*w89
    w120 = -phi_8
    w121 = phi_1 + w120
    w122 = ca.cos(w121)
    w123 = w119*w122
    w124 = w88 + (3/2000)*mu*w89
    w125 = -phi_9
    w126 = phi_1 + w125
    w127 = ca.cos(w126)
    w128 = w124*w127
    w129 = w88 + (1/2000)*mu*w89 + (1/10)*d_throat*length*m_debris
    w130 = phi_1 - phi_10
    w131 = ca.cos(w130)
    w132 = w129*w131
    w133 = -(1/100)*length*m_debris
    w134 = ca.sin(w91)
    w135 = -(13/2000)*mu*w5 + w133
    w136 = ca.sin(w101)
    w137 = -(11/2000)*mu*w5 + w133
    w138 = ca.sin(w106)
    w139 = -(9/2000)*mu*w5 + w133
    w140 = ca.sin(w111)
    w141 = -(7/2000)*mu*w5 + w133
    w142 = ca.sin(w116)
    w143 = -(3/400)*mu*w5 + w133
    w144 = ca.sin(w96)
    w145 = -(3/2000)*mu*w5 + w133
    w146 = ca.sin(w126)
    w147 = w133 - (1/400)*mu*w5
    w148 = ca.sin(w121)
    w149 = w133 - (1/2000)*mu*w5
    w150 = ca.sin(w130)
    w151 = (-(17/2000)*mu*w5 + w133)*w134 + w135*w136 + w137*w138 + w139*w140 + w141*w142 + w143*w144 + w145*w146 + w147*w148 + w149*w150
    w152 = phi_2 + w95
    w153 = ca.cos(w152)
    w154 = w94*w153
    w155 = phi_2 + w100
    w156 = ca.cos(w155)
    w157 = w99*w156
    w158 = phi_2 + w105
    w159 = ca.cos(w158)
    w160 = w104*w159
    w161 = phi_2 + w110
    w162 = ca.cos(w161)
    w163 = w109*w162
    w164 = phi_2 + w115
    w165 = ca.cos(w164)
    w166 = w114*w165
    w167 = phi_2 + w120
    w168 = ca.cos(w167)
    w169 = w119*w168
    w170 = phi_2 + w125
    w171 = ca.cos(w170)
    w172 = w124*w171
    w173 = phi_10 + w90
    w174 = ca.cos(w173)
    w175 = w129*w174
    w176 = ca.sin(w155)
    w177 = ca.sin(w158)
    w178 = ca.sin(w161)
    w179 = ca.sin(w164)
    w180 = ca.sin(w152)
    w181 = ca.sin(w170)
    w182 = ca.sin(w167)
    w183 = (1/100)*length*m_debris
    w184 = ca.sin(w173)
    w185 = w135*w176 + w137*w177 + w139*w178 + w141*w179 + w143*w180 + w145*w181 + w147*w182 + (w183 + (17/2000)*mu*w5)*w134 - w149*w184
    w186 = phi_3 + w100
    w187 = ca.cos(w186)
    w188 = w99*w187
    w189 = phi_3 + w105
    w190 = ca.cos(w189)
    w191 = w104*w190
    w192 = phi_3 + w110
    w193 = ca.cos(w192)
    w194 = w109*w193
    w195 = phi_3 + w115
    w196 = ca.cos(w195)
    w197 = w114*w196
    w198 = phi_3 + w120
    w199 = ca.cos(w198)
    w200 = w119*w199
    w201 = phi_3 + w125
    w202 = ca.cos(w201)
    w203 = w124*w202
    w204 = phi_10 + w95
    w205 = ca.cos(w204)
    w206 = w129*w205
    w207 = ca.sin(w186)
    w208 = ca.sin(w189)
    w209 = ca.sin(w192)
    w210 = ca.sin(w195)
    w211 = ca.sin(w201)
    w212 = ca.sin(w198)
    w213 = w183 + (3/400)*mu*w5
    w214 = ca.sin(w204)
    w215 = w135*w207 + w137*w208 + w139*w209 + w141*w210 + w145*w211 + w147*w212 + w213*w144 + w213*w180 - w149*w214
    w216 = phi_4 + w105
    w217 = ca.cos(w216)
    w218 = w104*w217
    w219 = phi_4 + w110
    w220 = ca.cos(w219)
    w221 = w109*w220
    w222 = phi_4 + w115
    w223 = ca.cos(w222)
    w224 = w114*w223
    w225 = phi_4 + w120
    w226 = ca.cos(w225)
    w227 = w119*w226
    w228 = phi_4 + w125
    w229 = ca.cos(w228)
    w230 = w124*w229
    w231 = phi_10 + w100
    w232 = ca.cos(w231)
    w233 = w129*w232
    w234 = ca.sin(w216)
    w235 = ca.sin(w219)
    w236 = ca.sin(w222)
    w237 = ca.sin(w228)
    w238 = ca.sin(w225)
    w239 = w183 + (13/2000)*mu*w5
    w240 = ca.sin(w231)
    w241 = w137*w234 + w139*w235 + w141*w236 + w145*w237 + w147*w238 + w239*w136 + w239*w176 + w239*w207 - w149*w240
    w242 = phi_5 + w110
    w243 = ca.cos(w242)
    w244 = w109*w243
    w245 = phi_5 + w115
    w246 = ca.cos(w245)
    w247 = w114*w246
    w248 = phi_5 + w120
    w249 = ca.cos(w248)
    w250 = w119*w249
    w251 = phi_5 + w125
    w252 = ca.cos(w251)
    w253 = w124*w252
    w254 = phi_10 + w105
    w255 = ca.cos(w254)
    w256 = w129*w255
    w257 = ca.sin(w242)
    w258 = ca.sin(w245)
    w259 = ca.sin(w251)
    w260 = ca.sin(w248)
    w261 = w183 + (11/2000)*mu*w5
    w262 = ca.sin(w254)
    w263 = w139*w257 + w141*w258 + w145*w259 + w147*w260 + w261*w138 + w261*w177 + w261*w208 + w261*w234 - w149*w262
    w264 = phi_6 + w115
    w265 = ca.cos(w264)
    w266 = w114*w265
    w267 = phi_6 + w120
    w268 = ca.cos(w267)
    w269 = w119*w268
    w270 = phi_6 + w125
    w271 = ca.cos(w270)
    w272 = w124*w271
    w273 = phi_10 + w110
    w274 = ca.cos(w273)
    w275 = w129*w274
    w276 = ca.sin(w264)
    w277 = ca.sin(w270)
    w278 = ca.sin(w267)
    w279 = w183 + (9/2000)*mu*w5
    w280 = ca.sin(w273)
    w281 = w141*w276 + w145*w277 + w147*w278 + w279*w140 + w279*w178 + w279*w209 + w279*w235 + w279*w257 - w149*w280
    w282 = phi_7 + w120
    w283 = ca.cos(w282)
    w284 = w119*w283
    w285 = phi_7 + w125
    w286 = ca.cos(w285)
    w287 = w124*w286
    w288 = phi_10 + w115
    w289 = ca.cos(w288)
    w290 = w129*w289
    w291 = ca.sin(w285)
    w292 = ca.sin(w282)
    w293 = w183 + (7/2000)*mu*w5
    w294 = ca.sin(w288)
    w295 = w145*w291 + w147*w292 + w293*w142 + w293*w179 + w293*w210 + w293*w236 + w293*w258 + w293*w276 - w149*w294
    w296 = phi_8 + w125
    w297 = ca.cos(w296)
    w298 = w124*w297
    w299 = phi_10 + w120
    w300 = ca.cos(w299)
    w301 = w129*w300
    w302 = ca.sin(w296)
    w303 = w183 + (1/400)*mu*w5
    w304 = ca.sin(w299)
    w305 = w145*w302 + w303*w148 + w303*w182 + w303*w212 + w303*w238 + w303*w260 + w303*w278 + w303*w292 - w149*w304
    w306 = phi_10 + w125
    w307 = ca.cos(w306)
    w308 = w129*w307
    w309 = w183 + (3/2000)*mu*w5
    w310 = ca.sin(w306)
    w311 = w309*w146 + w309*w181 + w309*w211 + w309*w237 + w309*w259 + w309*w277 + w309*w291 + w309*w302 - w149*w310
    w312 = (1/10)*d_throat*m_debris + w183 + (1/2000)*mu*w5
    w313 = w312*w150 - w312*w184 - w312*w214 - w312*w240 - w312*w262 - w312*w280 - w312*w294 - w312*w304 - w312*w310
    w314 = (1/50)*m_debris
    w315 = w314 + w38
    w316 = w314 + (1/1000)*length*mu
    w317 = w314 + w41
    w318 = w314 + (3/1000)*length*mu
    w319 = w314 + (7/1000)*length*mu
    w320 = w314 + (9/1000)*length*mu
    w321 = w314 + (11/1000)*length*mu
    w322 = w314 + (13/1000)*length*mu
    out_M = ca.SX(ca.Sparsity.triplet(14, 14, [0, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 13, 13, 13, 13, 13, 13, 13, 13, 13, 13, 13, 13, 13, 13]), ca.vertcat(
        w1,
        w3,
        w8,
        w11,
        w14,
        w17,
        w20,
        w23,
        w26,
        w29,
        w32,
        w35,
        w49,
        w1,
        w50,
        w51,
        w52,
        w53,
        w54,
        w55,
        w56,
        w57,
        w58,
        w59,
        w60,
        w62,
        w3,
        w50,
        J_tug + m_debris*w63 + length*mu*w63 + mu*w63*w0,
        w67,
        w69,
        w71,
        w73,
        w75,
        w77,
        w79,
        w81,
        w83,
        w85,
        w87,
        w8,
        w51,
        w67,
        w88 + (7/750)*mu*w89,
        w93,
        w98,
        w103,
        w108,
        w113,
        w118,
        w123,
        w128,
        w132,
        w151,
        w11,
        w52,
        w69,
        w93,
        w88 + (1/120)*mu*w89,
        w154,
        w157,
        w160,
        w163,
        w166,
        w169,
        w172,
        w175,
        w185,
        w14,
        w53,
        w71,
        w98,
        w154,
        w88 + (11/1500)*mu*w89,
        w188,
        w191,
        w194,
        w197,
        w200,
        w203,
        w206,
        w215,
        w17,
        w54,
        w73,
        w103,
        w157,
        w188,
        w88 + (19/3000)*mu*w89,
        w218,
        w221,
        w224,
        w227,
        w230,
        w233,
        w241,
        w20,
        w55,
        w75,
        w108,
        w160,
        w191,
        w218,
        w88 + (2/375)*mu*w89,
        w244,
        w247,
        w250,
        w253,
        w256,
        w263,
        w23,
        w56,
        w77,
        w113,
        w163,
        w194,
        w221,
        w244,
        w88 + (13/3000)*mu*w89,
        w266,
        w269,
        w272,
        w275,
        w281,
        w26,
        w57,
        w79,
        w118,
        w166,
        w197,
        w224,
        w247,
        w266,
        w88 + (1/300)*mu*w89,
        w284,
        w287,
        w290,
        w295,
        w29,
        w58,
        w81,
        w123,
        w169,
        w200,
        w227,
        w250,
        w269,
        w284,
        w88 + (7/3000)*mu*w89,
        w298,
        w301,
        w305,
        w32,
        w59,
        w83,
        w128,
        w172,
        w203,
        w230,
        w253,
        w272,
        w287,
        w298,
        w88 + (1/750)*mu*w89,
        w308,
        w311,
        w35,
        w60,
        w85,
        w132,
        w175,
        w206,
        w233,
        w256,
        w275,
        w290,
        w301,
        w308,
        J_debris + m_debris*(d_throat**2) + w88 + (1/3000)*mu*w89 + (1/5)*d_throat*length*m_debris,
        w313,
        w49,
        w62,
        w87,
        w151,
        w185,
        w215,
        w241,
        w263,
        w281,
        w295,
        w305,
        w311,
        w313,
        w36 + w315*w122 + w315*w168 + w315*w199 + w315*w226 + w315*w249 + w315*w268 + w315*w283 + w316*w131 + w316*w174 + w316*w205 + w316*w232 + w316*w255 + w316*w274 + w316*w289 + w316*w300 + w316*w307 + w317*w97 + w317*w153 + w318*w127 + w318*w171 + w318*w202 + w318*w229 + w318*w252 + w318*w271 + w318*w286 + w318*w297 + w319*w117 + w319*w165 + w319*w196 + w319*w223 + w319*w246 + w319*w265 + w320*w112 + w320*w162 + w320*w193 + w320*w220 + w320*w243 + w321*w107 + w321*w159 + w321*w190 + w321*w217 + w322*w102 + w322*w156 + w322*w187 + (w314 + (17/1000)*length*mu)*w92 + (19/400)*length*mu,
    ))
    return ca.Function("mass_matrix", [q, p], [out_M], ["q", "p"], ["M"])


def forces():
    """
    Generalised forces F(q, qd, p) of M q'' = F: joint springs and
    dampers, nozzle contact, minus the velocity-product inertia terms [N, N m].
    """
    q = ca.SX.sym("q", 14)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, phi_4, phi_5, phi_6, phi_7, phi_8, phi_9, phi_10, length = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 14)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, phi_4_dot, phi_5_dot, phi_6_dot, phi_7_dot, phi_8_dot, phi_9_dot, phi_10_dot, length_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = (1/5)*length_dot*m_debris*phi_10_dot + (3/200)*length*length_dot*mu*phi_10_dot
    w1 = ca.sin(phi_10)
    w2 = (1/5)*length_dot*m_debris*phi_1_dot + (57/200)*length*length_dot*mu*phi_1_dot
    w3 = ca.sin(phi_1)
    w4 = (1/5)*length_dot*m_debris*phi_2_dot + (51/200)*length*length_dot*mu*phi_2_dot
    w5 = ca.sin(phi_2)
    w6 = (1/5)*length_dot*m_debris*phi_3_dot + (9/40)*length*length_dot*mu*phi_3_dot
    w7 = ca.sin(phi_3)
    w8 = (1/5)*length_dot*m_debris*phi_4_dot + (39/200)*length*length_dot*mu*phi_4_dot
    w9 = ca.sin(phi_4)
    w10 = (1/5)*length_dot*m_debris*phi_5_dot + (33/200)*length*length_dot*mu*phi_5_dot
    w11 = ca.sin(phi_5)
    w12 = (1/5)*length_dot*m_debris*phi_6_dot + (27/200)*length*length_dot*mu*phi_6_dot
    w13 = ca.sin(phi_6)
    w14 = (1/5)*length_dot*m_debris*phi_7_dot + (21/200)*length*length_dot*mu*phi_7_dot
    w15 = ca.sin(phi_7)
    w16 = (1/5)*length_dot*m_debris*phi_8_dot + (3/40)*length*length_dot*mu*phi_8_dot
    w17 = ca.sin(phi_8)
    w18 = (1/5)*length_dot*m_debris*phi_9_dot + (9/200)*length*length_dot*mu*phi_9_dot
    w19 = ca.sin(phi_9)
    w20 = length_dot**2
    w21 = phi_8_dot**2
    w22 = length**2
    w23 = ca.cos(phi_8)
    w24 = phi_3_dot**2
    w25 = ca.cos(phi_3)
    w26 = (3/200)*mu*w20
    w27 = phi_9_dot**2
    w28 = ca.cos(phi_9)
    w29 = phi_7_dot**2
    w30 = ca.cos(phi_7)
    w31 = phi_6_dot**2
    w32 = ca.cos(phi_6)
    w33 = phi_5_dot**2
    w34 = ca.cos(phi_5)
    w35 = phi_4_dot**2
    w36 = ca.cos(phi_4)
    w37 = phi_2_dot**2
    w38 = ca.cos(phi_2)
    w39 = phi_1_dot**2
    w40 = ca.cos(phi_1)
    w41 = theta_tug_dot**2
    w42 = l_probe - length
    w43 = ca.cos(theta_tug)
    w44 = (1/200)*mu*w20
    w45 = phi_10_dot**2
    w46 = ca.cos(phi_10)
    w47 = ca.sin(theta_tug)
    w48 = -theta_tug
    w49 = phi_10 + w48
    w50 = ca.cos(w49)
    w51 = phi_1 + w48
    w52 = ca.cos(w51)
    w53 = phi_2 + w48
    w54 = ca.cos(w53)
    w55 = phi_3 + w48
    w56 = ca.cos(w55)
    w57 = phi_4 + w48
    w58 = ca.cos(w57)
    w59 = phi_5 + w48
    w60 = ca.cos(w59)
    w61 = phi_6 + w48
    w62 = ca.cos(w61)
    w63 = phi_7 + w48
    w64 = ca.cos(w63)
    w65 = phi_8 + w48
    w66 = ca.cos(w65)
    w67 = phi_9 + w48
    w68 = ca.cos(w67)
    w69 = ca.sin(w65)
    w70 = ca.sin(w55)
    w71 = ca.sin(w67)
    w72 = ca.sin(w63)
    w73 = ca.sin(w61)
    w74 = ca.sin(w59)
    w75 = ca.sin(w57)
    w76 = ca.sin(w53)
    w77 = ca.sin(w51)
    w78 = ca.sin(w49)
    w79 = 1/length
    w80 = phi_1_dot - theta_tug_dot
    w81 = (1/10)*a_root*length*m_debris*w41
    w82 = (1/50)*length*length_dot*m_debris*phi_10_dot + (3/2000)*length_dot*mu*phi_10_dot*w22
    w83 = phi_1 - phi_10
    w84 = ca.cos(w83)
    w85 = (1/50)*length*length_dot*m_debris*phi_2_dot
    w86 = -phi_2
    w87 = phi_1 + w86
    w88 = ca.cos(w87)
    w89 = (1/50)*length*length_dot*m_debris*phi_3_dot
    w90 = w89 + (9/400)*length_dot*mu*phi_3_dot*w22
    w91 = -phi_3
    w92 = phi_1 + w91
    w93 = ca.cos(w92)
    w94 = (1/50)*length*length_dot*m_debris*phi_4_dot
    w95 = w94 + (39/2000)*length_dot*mu*phi_4_dot*w22
    w96 = -phi_4
    w97 = phi_1 + w96
    w98 = ca.cos(w97)
    w99 = (1/50)*length*length_dot*m_debris*phi_5_dot
    w100 = w99 + (33/2000)*length_dot*mu*phi_5_dot*w22
    w101 = -phi_5
    w102 = phi_1 + w101
    w103 = ca.cos(w102)
    w104 = (1/50)*length*length_dot*m_debris*phi_6_dot
    w105 = w104 + (27/2000)*length_dot*mu*phi_6_dot*w22
    w106 = -phi_6
    w107 = phi_1 + w106
    w108 = ca.cos(w107)
    w109 = (1/50)*length*length_dot*m_debris*phi_7_dot
    w110 = w109 + (21/2000)*length_dot*mu*phi_7_dot*w22
    w111 = -phi_7
    w112 = phi_1 + w111
    w113 = ca.cos(w112)
    w114 = (1/50)*length*length_dot*m_debris*phi_8_dot
    w115 = w114 + (3/400)*length_dot*mu*phi_8_dot*w22
    w116 = -phi_8
    w117 = phi_1 + w116
    w118 = ca.cos(w117)
    w119 = (1/50)*length*length_dot*m_debris*phi_9_dot
    w120 = w119 + (9/2000)*length_dot*mu*phi_9_dot*w22
    w121 = -phi_9
    w122 = phi_1 + w121
    w123 = ca.cos(w122)
    w124 = length**3
    w125 = ca.sin(w87)
    w126 = -(13/2000)*length*mu*w20 + (1/100)*m_debris*w22*w35 + (13/2000)*mu*w124*w35
    w127 = ca.sin(w97)
    w128 = -(11/2000)*length*mu*w20 + (1/100)*m_debris*w22*w33 + (11/2000)*mu*w124*w33
    w129 = ca.sin(w102)
    w130 = -(9/2000)*length*mu*w20 + (1/100)*m_debris*w22*w31 + (9/2000)*mu*w124*w31
    w131 = ca.sin(w107)
    w132 = -(7/2000)*length*mu*w20 + (1/100)*m_debris*w22*w29 + (7/2000)*mu*w124*w29
    w133 = ca.sin(w112)
    w134 = -(3/400)*length*mu*w20 + (1/100)*m_debris*w22*w24 + (3/400)*mu*w124*w24
    w135 = ca.sin(w92)
    w136 = -(3/2000)*length*mu*w20 + (1/100)*m_debris*w22*w27 + (3/2000)*mu*w124*w27
    w137 = ca.sin(w122)
    w138 = -(1/400)*length*mu*w20 + (1/100)*m_debris*w22*w21 + (1/400)*mu*w124*w21
    w139 = ca.sin(w117)
    w140 = -(1/2000)*length*mu*w20 + (1/100)*m_debris*w22*w45 + (1/2000)*mu*w124*w45 + (1/10)*d_throat*length*m_debris*w45
    w141 = ca.sin(w83)
    w142 = phi_2_dot - phi_1_dot
    w143 = phi_2 - phi_1
    w144 = phi_10 + w86
    w145 = ca.sin(w144)
    w146 = ca.cos(w144)
    w147 = (1/50)*length*length_dot*m_debris*phi_1_dot
    w148 = phi_2 + w91
    w149 = ca.cos(w148)
    w150 = phi_2 + w96
    w151 = ca.cos(w150)
    w152 = phi_2 + w101
    w153 = ca.cos(w152)
    w154 = phi_2 + w106
    w155 = ca.cos(w154)
    w156 = phi_2 + w111
    w157 = ca.cos(w156)
    w158 = phi_2 + w116
    w159 = ca.cos(w158)
    w160 = phi_2 + w121
    w161 = ca.cos(w160)
    w162 = -(1/100)*m_debris*w22*w39
    w163 = ca.sin(w150)
    w164 = ca.sin(w152)
    w165 = ca.sin(w154)
    w166 = ca.sin(w156)
    w167 = ca.sin(w148)
    w168 = ca.sin(w160)
    w169 = ca.sin(w158)
    w170 = phi_3_dot - phi_2_dot
    w171 = phi_3 + w86
    w172 = phi_10 + w91
    w173 = ca.sin(w172)
    w174 = ca.cos(w172)
    w175 = phi_3 + w96
    w176 = ca.cos(w175)
    w177 = phi_3 + w101
    w178 = ca.cos(w177)
    w179 = phi_3 + w106
    w180 = ca.cos(w179)
    w181 = phi_3 + w111
    w182 = ca.cos(w181)
    w183 = phi_3 + w116
    w184 = ca.cos(w183)
    w185 = phi_3 + w121
    w186 = ca.cos(w185)
    w187 = ca.sin(w175)
    w188 = ca.sin(w177)
    w189 = ca.sin(w179)
    w190 = ca.sin(w181)
    w191 = (3/400)*length*mu*w20
    w192 = -(1/100)*m_debris*w22*w37
    w193 = ca.sin(w185)
    w194 = ca.sin(w183)
    w195 = phi_4_dot - phi_3_dot
    w196 = phi_4 + w91
    w197 = phi_10 + w96
    w198 = ca.sin(w197)
    w199 = ca.cos(w197)
    w200 = phi_4 + w101
    w201 = ca.cos(w200)
    w202 = phi_4 + w106
    w203 = ca.cos(w202)
    w204 = phi_4 + w111
    w205 = ca.cos(w204)
    w206 = phi_4 + w116
    w207 = ca.cos(w206)
    w208 = phi_4 + w121
    w209 = ca.cos(w208)
    w210 = (13/2000)*length*mu*w20
    w211 = -(1/100)*m_debris*w22*w24
    w212 = ca.sin(w200)
    w213 = ca.sin(w202)
    w214 = ca.sin(w204)
    w215 = ca.sin(w208)
    w216 = ca.sin(w206)
    w217 = phi_5_dot - phi_4_dot
    w218 = phi_5 + w96
    w219 = phi_10 + w101
    w220 = ca.sin(w219)
    w221 = ca.cos(w219)
    w222 = phi_5 + w106
    w223 = ca.cos(w222)
    w224 = phi_5 + w111
    w225 = ca.cos(w224)
    w226 = phi_5 + w116
    w227 = ca.cos(w226)
    w228 = phi_5 + w121
    w229 = ca.cos(w228)
    w230 = (11/2000)*length*mu*w20
    w231 = -(1/100)*m_debris*w22*w35
    w232 = ca.sin(w222)
    w233 = ca.sin(w224)
    w234 = ca.sin(w228)
    w235 = ca.sin(w226)
    w236 = phi_6_dot - phi_5_dot
    w237 = phi_6 + w101
    w238 = phi_10 + w106
    w239 = ca.sin(w238)
    w240 = ca.cos(w238)
    w241 = phi_6 + w111
    w242 = ca.cos(w241)
    w243 = phi_6 + w116
    w244 = ca.cos(w243)
    w245 = phi_6 + w121
    w246 = ca.cos(w245)
    w247 = (9/2000)*length*mu*w20
    w248 = -(1/100)*m_debris*w22*w33
    w249 = ca.sin(w241)
    w250 = ca.sin(w245)
    w251 = ca.sin(w243)
    w252 = phi_7_dot - phi_6_dot
    w253 = phi_7 + w106
    w254 = phi_10 + w111
    w255 = ca.sin(w254)
    w256 = ca.cos(w254)
    w257 = phi_7 + w116
    w258 = ca.cos(w257)
    w259 = phi_7 + w121
    w260 = ca.cos(w259)
    w261 = (7/2000)*length*mu*w20
    w262 = -(1/100)*m_debris*w22*w31
    w263 = ca.sin(w259)
    w264 = ca.sin(w257)
    w265 = phi_8_dot - phi_7_dot
    w266 = phi_8 + w111
    w267 = phi_10 + w116
    w268 = ca.sin(w267)
    w269 = ca.cos(w267)
    w270 = phi_8 + w121
    w271 = ca.cos(w270)
    w272 = ca.sin(w270)
    w273 = (1/400)*length*mu*w20
    w274 = -(1/100)*m_debris*w22*w29
    w275 = phi_9_dot - phi_8_dot
    w276 = phi_9 + w116
    w277 = phi_10 + w121
    w278 = ca.sin(w277)
    w279 = ca.cos(w277)
    w280 = (3/2000)*length*mu*w20
    w281 = -(1/100)*m_debris*w22*w21
    w282 = phi_10_dot - phi_9_dot
    w283 = (1/2000)*length*mu*w20
    w284 = -(1/50)*length_dot*m_debris*phi_2_dot
    w285 = (1/50)*length_dot*m_debris*phi_10_dot
    w286 = (3/2000)*length*length_dot*mu*phi_10_dot
    w287 = -(1/50)*length_dot*m_debris*phi_3_dot
    w288 = -(1/50)*length_dot*m_debris*phi_4_dot
    w289 = -(1/50)*length_dot*m_debris*phi_5_dot
    w290 = -(1/50)*length_dot*m_debris*phi_6_dot
    w291 = -(1/50)*length_dot*m_debris*phi_7_dot
    w292 = -(1/50)*length_dot*m_debris*phi_8_dot
    w293 = -(1/10)*a_root*m_debris*w41
    w294 = -(1/50)*length_dot*m_debris*phi_1_dot
    w295 = (1/50)*length_dot*m_debris*phi_3_dot
    w296 = (9/400)*length*length_dot*mu*phi_3_dot
    w297 = (1/50)*length_dot*m_debris*phi_4_dot
    w298 = (39/2000)*length*length_dot*mu*phi_4_dot
    w299 = (1/50)*length_dot*m_debris*phi_5_dot
    w300 = (33/2000)*length*length_dot*mu*phi_5_dot
    w301 = (1/50)*length_dot*m_debris*phi_6_dot
    w302 = (27/2000)*length*length_dot*mu*phi_6_dot
    w303 = (1/50)*length_dot*m_debris*phi_7_dot
    w304 = (21/2000)*length*length_dot*mu*phi_7_dot
    w305 = (1/50)*length_dot*m_debris*phi_8_dot
    w306 = (3/400)*length*length_dot*mu*phi_8_dot
    w307 = (1/50)*length_dot*m_debris*phi_9_dot
    w308 = (9/2000)*length*length_dot*mu*phi_9_dot
    w309 = -(1/100)*length*m_debris*w39
    w310 = -(1/100)*length*m_debris*w21
    w311 = -(1/400)*mu*w22*w21
    w312 = -(1/100)*length*m_debris*w37
    w313 = -(1/100)*length*m_debris*w24
    w314 = -(1/100)*length*m_debris*w35
    w315 = -(1/100)*length*m_debris*w33
    w316 = -(1/100)*length*m_debris*w31
    w317 = -(1/100)*length*m_debris*w29
    w318 = -(3/400)*mu*w22*w24
    w319 = (3/1000)*mu*w20
    w320 = -(3/2000)*mu*w22*w27
    w321 = -(1/100)*length*m_debris*w27
    w322 = (7/1000)*mu*w20
    w323 = -(7/2000)*mu*w22*w29
    w324 = (9/1000)*mu*w20
    w325 = -(9/2000)*mu*w22*w31
    w326 = (11/1000)*mu*w20
    w327 = -(11/2000)*mu*w22*w33
    w328 = (13/1000)*mu*w20
    w329 = -(13/2000)*mu*w22*w35
    w330 = (1/1000)*mu*w20
    w331 = -(1/10)*d_throat*m_debris*w45
    w332 = -(1/100)*length*m_debris*w45
    w333 = -(1/2000)*mu*w22*w45
    w334 = x_tug_dot**2
    w335 = y_tug_dot**2
    w336 = (a_root**2)*w41
    w337 = -2*a_root*theta_tug_dot*x_tug_dot*w47
    w338 = 2*a_root*theta_tug_dot*y_tug_dot*w43
    w339 = (1/10)*length_dot*x_tug_dot
    w340 = -(1/10)*length_dot*y_tug_dot
    w341 = (1/100)*w20
    w342 = (1/5)*length_dot*x_tug_dot
    w343 = (w342 + (1/5)*length*phi_1_dot*y_tug_dot)*w40
    w344 = -(1/100)*length*length_dot*phi_1_dot
    w345 = -(1/5)*length_dot*y_tug_dot
    w346 = -(w345 + (1/5)*length*phi_1_dot*x_tug_dot)*w3
    w347 = (1/100)*w22*w39
    w348 = (1/5)*a_root*length_dot*theta_tug_dot*w77
    w349 = (1/5)*a_root*length*phi_1_dot*theta_tug_dot*w52
    w350 = (1/50)*w20
    w351 = (w350 + (1/50)*phi_1_dot*phi_2_dot*w22)*w88
    w352 = (w342 + (1/5)*length*phi_2_dot*y_tug_dot)*w38
    w353 = -(1/50)*length*length_dot*phi_1_dot
    w354 = (w353 + (1/50)*length*length_dot*phi_2_dot)*w125
    w355 = (1/100)*length*length_dot*phi_3_dot
    w356 = -(1/100)*length*length_dot*phi_2_dot
    w357 = -(w345 + (1/5)*length*phi_2_dot*x_tug_dot)*w5
    w358 = (1/100)*w22*w37
    w359 = (1/5)*a_root*length_dot*theta_tug_dot*w76
    w360 = (1/5)*a_root*length*phi_2_dot*theta_tug_dot*w54
    w361 = (w350 + (1/50)*phi_1_dot*phi_3_dot*w22)*w93
    w362 = (w350 + (1/50)*phi_2_dot*phi_3_dot*w22)*w149
    w363 = (w342 + (1/5)*length*phi_3_dot*y_tug_dot)*w25
    w364 = (1/50)*length*length_dot*phi_3_dot
    w365 = (w353 + w364)*w135
    w366 = -(1/50)*length*length_dot*phi_2_dot
    w367 = (w366 + w364)*w167
    w368 = (1/100)*length*length_dot*phi_4_dot
    w369 = -(1/100)*length*length_dot*phi_3_dot
    w370 = -(w345 + (1/5)*length*phi_3_dot*x_tug_dot)*w7
    w371 = (1/100)*w22*w24
    w372 = (1/5)*a_root*length_dot*theta_tug_dot*w70
    w373 = (1/5)*a_root*length*phi_3_dot*theta_tug_dot*w56
    w374 = (w350 + (1/50)*phi_1_dot*phi_4_dot*w22)*w98
    w375 = (w350 + (1/50)*phi_2_dot*phi_4_dot*w22)*w151
    w376 = (w350 + (1/50)*phi_3_dot*phi_4_dot*w22)*w176
    w377 = (w342 + (1/5)*length*phi_4_dot*y_tug_dot)*w36
    w378 = (1/50)*length*length_dot*phi_4_dot
    w379 = (w353 + w378)*w127
    w380 = (w366 + w378)*w163
    w381 = -(1/50)*length*length_dot*phi_3_dot
    w382 = (w381 + w378)*w187
    w383 = (1/100)*length*length_dot*phi_5_dot
    w384 = -(1/100)*length*length_dot*phi_4_dot
    w385 = -(w345 + (1/5)*length*phi_4_dot*x_tug_dot)*w9
    w386 = (1/100)*w22*w35
    w387 = (1/5)*a_root*length_dot*theta_tug_dot*w75
    w388 = (1/5)*a_root*length*phi_4_dot*theta_tug_dot*w58
    w389 = (w350 + (1/50)*phi_1_dot*phi_5_dot*w22)*w103
    w390 = (w350 + (1/50)*phi_2_dot*phi_5_dot*w22)*w153
    w391 = (w350 + (1/50)*phi_3_dot*phi_5_dot*w22)*w178
    w392 = (w350 + (1/50)*phi_4_dot*phi_5_dot*w22)*w201
    w393 = (w342 + (1/5)*length*phi_5_dot*y_tug_dot)*w34
    w394 = (1/50)*length*length_dot*phi_5_dot
    w395 = (w353 + w394)*w129
    w396 = (w366 + w394)*w164
    w397 = (w381 + w394)*w188
    w398 = -(1/50)*length*length_dot*phi_4_dot
    w399 = (w398 + w394)*w212
    w400 = (1/100)*length*length_dot*phi_6_dot
    w401 = -(1/100)*length*length_dot*phi_5_dot
    w402 = -(w345 + (1/5)*length*phi_5_dot*x_tug_dot)*w11
    w403 = (1/100)*w22*w33
    w404 = (1/5)*a_root*length_dot*theta_tug_dot*w74
    w405 = (1/5)*a_root*length*phi_5_dot*theta_tug_dot*w60
    w406 = (w350 + (1/50)*phi_1_dot*phi_6_dot*w22)*w108
    w407 = (w350 + (1/50)*phi_2_dot*phi_6_dot*w22)*w155
    w408 = (w350 + (1/50)*phi_3_dot*phi_6_dot*w22)*w180
    w409 = (w350 + (1/50)*phi_4_dot*phi_6_dot*w22)*w203
    w410 = (w350 + (1/50)*phi_5_dot*phi_6_dot*w22)*w223
    w411 = (w342 + (1/5)*length*phi_6_dot*y_tug_dot)*w32
    w412 = (1/50)*length*length_dot*phi_6_dot
    w413 = (w353 + w412)*w131
    w414 = (w366 + w412)*w165
    w415 = (w381 + w412)*w189
    w416 = (w398 + w412)*w213
    w417 = -(1/50)*length*length_dot*phi_5_dot
    w418 = (w417 + w412)*w232
    w419 = (1/100)*length*length_dot*phi_7_dot
    w420 = -(1/100)*length*length_dot*phi_6_dot
    w421 = -(w345 + (1/5)*length*phi_6_dot*x_tug_dot)*w13
    w422 = (1/100)*w22*w31
    w423 = (1/5)*a_root*length_dot*theta_tug_dot*w73
    w424 = (1/5)*a_root*length*phi_6_dot*theta_tug_dot*w62
    w425 = (w350 + (1/50)*phi_1_dot*phi_7_dot*w22)*w113
    w426 = (w350 + (1/50)*phi_2_dot*phi_7_dot*w22)*w157
    w427 = (w350 + (1/50)*phi_3_dot*phi_7_dot*w22)*w182
    w428 = (w350 + (1/50)*phi_4_dot*phi_7_dot*w22)*w205
    w429 = (w350 + (1/50)*phi_5_dot*phi_7_dot*w22)*w225
    w430 = (w350 + (1/50)*phi_6_dot*phi_7_dot*w22)*w242
    w431 = (w342 + (1/5)*length*phi_7_dot*y_tug_dot)*w30
    w432 = (1/50)*length*length_dot*phi_7_dot
    w433 = (w353 + w432)*w133
    w434 = (w366 + w432)*w166
    w435 = (w381 + w432)*w190
    w436 = (w398 + w432)*w214
    w437 = (w417 + w432)*w233
    w438 = -(1/50)*length*length_dot*phi_6_dot
    w439 = (w438 + w432)*w249
    w440 = (1/100)*length*length_dot*phi_8_dot
    w441 = -(1/100)*length*length_dot*phi_7_dot
    w442 = -(w345 + (1/5)*length*phi_7_dot*x_tug_dot)*w15
    w443 = (1/100)*w22*w29
    w444 = (1/5)*a_root*length_dot*theta_tug_dot*w72
    w445 = (1/5)*a_root*length*phi_7_dot*theta_tug_dot*w64
    w446 = (w350 + (1/50)*phi_1_dot*phi_8_dot*w22)*w118
    w447 = (w350 + (1/50)*phi_2_dot*phi_8_dot*w22)*w159
    w448 = (w350 + (1/50)*phi_3_dot*phi_8_dot*w22)*w184
    w449 = (w350 + (1/50)*phi_4_dot*phi_8_dot*w22)*w207
    w450 = (w350 + (1/50)*phi_5_dot*phi_8_dot*w22)*w227
    w451 = (w350 + (1/50)*phi_6_dot*phi_8_dot*w22)*w244
    w452 = (w350 + (1/50)*phi_7_dot*phi_8_dot*w22)*w258
    w453 = (w342 + (1/5)*length*phi_8_dot*y_tug_dot)*w23
    w454 = (1/50)*length*length_dot*phi_8_dot
    w455 = (w353 + w454)*w139
    w456 = (w366 + w454)*w169
    w457 = (w381 + w454)*w194
    w458 = (w398 + w454)*w216
    w459 = (w417 + w454)*w235
    w460 = (w438 + w454)*w251
    w461 = -(1/50)*length*length_dot*phi_7_dot
    w462 = (w461 + w454)*w264
    w463 = (1/100)*length*length_dot*phi_9_dot
    w464 = -(1/100)*length*length_dot*phi_8_dot
    w465 = -(w345 + (1/5)*length*phi_8_dot*x_tug_dot)*w17
    w466 = (1/100)*w22*w21
    w467 = (1/5)*a_root*length_dot*theta_tug_dot*w69
    w468 = (1/5)*a_root*length*phi_8_dot*theta_tug_dot*w66
    w469 = (1/50)*length*length_dot*phi_9_dot
    w470 = (1/100)*length*length_dot*phi_10_dot
    out_F = ca.SX(ca.Sparsity.triplet(14, 1, [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]), ca.vertcat(
        w0*w1 + w2*w3 + w4*w5 + w6*w7 + w8*w9 + w10*w11 + w12*w13 + w14*w15 + w16*w17 + w18*w19 - ((1/40)*mu*w20 - (1/10)*length*m_debris*w21 - (1/40)*mu*w22*w21)*w23 - ((3/40)*mu*w20 - (3/40)*mu*w22*w24 - (1/10)*length*m_debris*w24)*w25 - (w26 - (3/200)*mu*w22*w27 - (1/10)*length*m_debris*w27)*w28 - ((7/200)*mu*w20 - (7/200)*mu*w22*w29 - (1/10)*length*m_debris*w29)*w30 - ((9/200)*mu*w20 - (9/200)*mu*w22*w31 - (1/10)*length*m_debris*w31)*w32 - ((11/200)*mu*w20 - (11/200)*mu*w22*w33 - (1/10)*length*m_debris*w33)*w34 - ((13/200)*mu*w20 - (13/200)*mu*w22*w35 - (1/10)*length*m_debris*w35)*w36 - ((17/200)*mu*w20 - (17/200)*mu*w22*w37 - (1/10)*length*m_debris*w37)*w38 - ((19/200)*mu*w20 - (19/200)*mu*w22*w39 - (1/10)*length*m_debris*w39)*w40 - (-a_root*m_debris*w41 - a_root*length*mu*w41 - a_root*mu*w41*w42)*w43 - (w44 - d_throat*m_debris*w45 - (1/10)*length*m_debris*w45 - (1/200)*mu*w22*w45)*w46,
        (-(19/200)*mu*w20 + (1/10)*length*m_debris*w39 + (19/200)*mu*w22*w39)*w3 + (-(17/200)*mu*w20 + (1/10)*length*m_debris*w37 + (17/200)*mu*w22*w37)*w5 + (-(13/200)*mu*w20 + (1/10)*length*m_debris*w35 + (13/200)*mu*w22*w35)*w9 + (-(11/200)*mu*w20 + (1/10)*length*m_debris*w33 + (11/200)*mu*w22*w33)*w11 + (-(9/200)*mu*w20 + (1/10)*length*m_debris*w31 + (9/200)*mu*w22*w31)*w13 + (-(7/200)*mu*w20 + (1/10)*length*m_debris*w29 + (7/200)*mu*w22*w29)*w15 + (-(3/40)*mu*w20 + (1/10)*length*m_debris*w24 + (3/40)*mu*w22*w24)*w7 + (-(3/200)*mu*w20 + (1/10)*length*m_debris*w27 + (3/200)*mu*w22*w27)*w19 + (-(1/40)*mu*w20 + (1/10)*length*m_debris*w21 + (1/40)*mu*w22*w21)*w17 + (a_root*m_debris*w41 + a_root*length*mu*w41 + a_root*mu*w41*w42)*w47 + (-(1/200)*mu*w20 + d_throat*m_debris*w45 + (1/10)*length*m_debris*w45 + (1/200)*mu*w22*w45)*w1 - w0*w46 - w2*w40 - w4*w38 - w6*w25 - w8*w36 - w10*w34 - w12*w32 - w14*w30 - w16*w23 - w18*w28,
        -((1/5)*a_root*length_dot*m_debris*phi_10_dot + (3/200)*a_root*length*length_dot*mu*phi_10_dot)*w50 - ((1/5)*a_root*length_dot*m_debris*phi_1_dot + (57/200)*a_root*length*length_dot*mu*phi_1_dot)*w52 - ((1/5)*a_root*length_dot*m_debris*phi_2_dot + (51/200)*a_root*length*length_dot*mu*phi_2_dot)*w54 - ((1/5)*a_root*length_dot*m_debris*phi_3_dot + (9/40)*a_root*length*length_dot*mu*phi_3_dot)*w56 - ((1/5)*a_root*length_dot*m_debris*phi_4_dot + (39/200)*a_root*length*length_dot*mu*phi_4_dot)*w58 - ((1/5)*a_root*length_dot*m_debris*phi_5_dot + (33/200)*a_root*length*length_dot*mu*phi_5_dot)*w60 - ((1/5)*a_root*length_dot*m_debris*phi_6_dot + (27/200)*a_root*length*length_dot*mu*phi_6_dot)*w62 - ((1/5)*a_root*length_dot*m_debris*phi_7_dot + (21/200)*a_root*length*length_dot*mu*phi_7_dot)*w64 - ((1/5)*a_root*length_dot*m_debris*phi_8_dot + (3/40)*a_root*length*length_dot*mu*phi_8_dot)*w66 - ((1/5)*a_root*length_dot*m_debris*phi_9_dot + (9/200)*a_root*length*length_dot*mu*phi_9_dot)*w68 - ((1/40)*a_root*mu*w20 - (1/10)*a_root*length*m_debris*w21 - (1/40)*a_root*mu*w22*w21)*w69 - ((3/40)*a_root*mu*w20 - (3/40)*a_root*mu*w22*w24 - (1/10)*a_root*length*m_debris*w24)*w70 - ((3/200)*a_root*mu*w20 - (3/200)*a_root*mu*w22*w27 - (1/10)*a_root*length*m_debris*w27)*w71 - ((7/200)*a_root*mu*w20 - (7/200)*a_root*mu*w22*w29 - (1/10)*a_root*length*m_debris*w29)*w72 - ((9/200)*a_root*mu*w20 - (9/200)*a_root*mu*w22*w31 - (1/10)*a_root*length*m_debris*w31)*w73 - ((11/200)*a_root*mu*w20 - (11/200)*a_root*mu*w22*w33 - (1/10)*a_root*length*m_debris*w33)*w74 - ((13/200)*a_root*mu*w20 - (13/200)*a_root*mu*w22*w35 - (1/10)*a_root*length*m_debris*w35)*w75 - ((17/200)*a_root*mu*w20 - (17/200)*a_root*mu*w22*w37 - (1/10)*a_root*length*m_debris*w37)*w76 - ((19/200)*a_root*mu*w20 - (19/200)*a_root*mu*w22*w39 - (1/10)*a_root*length*m_debris*w39)*w77 - ((1/200)*a_root*mu*w20 - a_root*d_throat*m_debris*w45 - (1/10)*a_root*length*m_debris*w45 - (1/200)*a_root*mu*w22*w45)*w78 + 10*D_bend*w79*w80 + 10*EJ*w79*w51,
        -(w81 + (19/200)*a_root*mu*w22*w41)*w77 - w82*w84 - (w85 + (51/2000)*length_dot*mu*phi_2_dot*w22)*w88 - w90*w93 - w95*w98 - w100*w103 - w105*w108 - w110*w113 - w115*w118 - w120*w123 - (-(17/2000)*length*mu*w20 + (1/100)*m_debris*w22*w37 + (17/2000)*mu*w124*w37)*w125 - w126*w127 - w128*w129 - w130*w131 - w132*w133 - w134*w135 - w136*w137 - w138*w139 - w140*w141 - 10*D_bend*w79*w80 - 10*EJ*w79*w51 + 10*D_bend*w79*w142 + 10*EJ*w79*w143 - (7/250)*length_dot*mu*phi_1_dot*w22 - (1/50)*length*length_dot*m_debris*phi_1_dot - (19/200)*length*length_dot*mu*y_tug_dot*w40 + (19/200)*length*length_dot*mu*x_tug_dot*w3 - (19/200)*a_root*length*length_dot*mu*theta_tug_dot*w52,
        w140*w145 - (w81 + (17/200)*a_root*mu*w22*w41)*w76 - w82*w146 - (w147 + (51/2000)*length_dot*mu*phi_1_dot*w22)*w88 - w90*w149 - w95*w151 - w100*w153 - w105*w155 - w110*w157 - w115*w159 - w120*w161 - (-(17/2000)*mu*w124*w39 + w162 + (17/2000)*length*mu*w20)*w125 - w126*w163 - w128*w164 - w130*w165 - w132*w166 - w134*w167 - w136*w168 - w138*w169 - 10*D_bend*w79*w142 - 10*EJ*w79*w143 + 10*D_bend*w79*w170 + 10*EJ*w79*w171 - (1/40)*length_dot*mu*phi_2_dot*w22 - (1/50)*length*length_dot*m_debris*phi_2_dot - (17/200)*length*length_dot*mu*y_tug_dot*w38 + (17/200)*length*length_dot*mu*x_tug_dot*w5 - (17/200)*a_root*length*length_dot*mu*theta_tug_dot*w54,
        w140*w173 - (w81 + (3/40)*a_root*mu*w22*w41)*w70 - w82*w174 - (w147 + (9/400)*length_dot*mu*phi_1_dot*w22)*w93 - (w85 + (9/400)*length_dot*mu*phi_2_dot*w22)*w149 - w95*w176 - w100*w178 - w105*w180 - w110*w182 - w115*w184 - w120*w186 - w126*w187 - w128*w188 - w130*w189 - w132*w190 - (-(3/400)*mu*w124*w39 + w162 + w191)*w135 - (-(3/400)*mu*w124*w37 + w192 + w191)*w167 - w136*w193 - w138*w194 - 10*D_bend*w79*w170 - 10*EJ*w79*w171 + 10*D_bend*w79*w195 + 10*EJ*w79*w196 - (11/500)*length_dot*mu*phi_3_dot*w22 - (1/50)*length*length_dot*m_debris*phi_3_dot - (3/40)*length*length_dot*mu*y_tug_dot*w25 + (3/40)*length*length_dot*mu*x_tug_dot*w7 - (3/40)*a_root*length*length_dot*mu*theta_tug_dot*w56,
        w140*w198 - (w81 + (13/200)*a_root*mu*w22*w41)*w75 - w82*w199 - (w147 + (39/2000)*length_dot*mu*phi_1_dot*w22)*w98 - (w85 + (39/2000)*length_dot*mu*phi_2_dot*w22)*w151 - (w89 + (39/2000)*length_dot*mu*phi_3_dot*w22)*w176 - w100*w201 - w105*w203 - w110*w205 - w115*w207 - w120*w209 - (-(13/2000)*mu*w124*w39 + w162 + w210)*w127 - (-(13/2000)*mu*w124*w37 + w192 + w210)*w163 - (-(13/2000)*mu*w124*w24 + w211 + w210)*w187 - w128*w212 - w130*w213 - w132*w214 - w136*w215 - w138*w216 - 10*D_bend*w79*w195 - 10*EJ*w79*w196 + 10*D_bend*w79*w217 + 10*EJ*w79*w218 - (19/1000)*length_dot*mu*phi_4_dot*w22 - (1/50)*length*length_dot*m_debris*phi_4_dot - (13/200)*length*length_dot*mu*y_tug_dot*w36 + (13/200)*length*length_dot*mu*x_tug_dot*w9 - (13/200)*a_root*length*length_dot*mu*theta_tug_dot*w58,
        w140*w220 - (w81 + (11/200)*a_root*mu*w22*w41)*w74 - w82*w221 - (w147 + (33/2000)*length_dot*mu*phi_1_dot*w22)*w103 - (w85 + (33/2000)*length_dot*mu*phi_2_dot*w22)*w153 - (w89 + (33/2000)*length_dot*mu*phi_3_dot*w22)*w178 - (w94 + (33/2000)*length_dot*mu*phi_4_dot*w22)*w201 - w105*w223 - w110*w225 - w115*w227 - w120*w229 - (-(11/2000)*mu*w124*w39 + w162 + w230)*w129 - (-(11/2000)*mu*w124*w37 + w192 + w230)*w164 - (-(11/2000)*mu*w124*w24 + w211 + w230)*w188 - (-(11/2000)*mu*w124*w35 + w231 + w230)*w212 - w130*w232 - w132*w233 - w136*w234 - w138*w235 - 10*D_bend*w79*w217 - 10*EJ*w79*w218 + 10*D_bend*w79*w236 + 10*EJ*w79*w237 - (2/125)*length_dot*mu*phi_5_dot*w22 - (1/50)*length*length_dot*m_debris*phi_5_dot - (11/200)*length*length_dot*mu*y_tug_dot*w34 + (11/200)*length*length_dot*mu*x_tug_dot*w11 - (11/200)*a_root*length*length_dot*mu*theta_tug_dot*w60,
        w140*w239 - (w81 + (9/200)*a_root*mu*w22*w41)*w73 - w82*w240 - (w147 + (27/2000)*length_dot*mu*phi_1_dot*w22)*w108 - (w85 + (27/2000)*length_dot*mu*phi_2_dot*w22)*w155 - (w89 + (27/2000)*length_dot*mu*phi_3_dot*w22)*w180 - (w94 + (27/2000)*length_dot*mu*phi_4_dot*w22)*w203 - (w99 + (27/2000)*length_dot*mu*phi_5_dot*w22)*w223 - w110*w242 - w115*w244 - w120*w246 - (-(9/2000)*mu*w124*w39 + w162 + w247)*w131 - (-(9/2000)*mu*w124*w37 + w192 + w247)*w165 - (-(9/2000)*mu*w124*w24 + w211 + w247)*w189 - (-(9/2000)*mu*w124*w35 + w231 + w247)*w213 - (-(9/2000)*mu*w124*w33 + w248 + w247)*w232 - w132*w249 - w136*w250 - w138*w251 - 10*D_bend*w79*w236 - 10*EJ*w79*w237 + 10*D_bend*w79*w252 + 10*EJ*w79*w253 - (13/1000)*length_dot*mu*phi_6_dot*w22 - (1/50)*length*length_dot*m_debris*phi_6_dot - (9/200)*length*length_dot*mu*y_tug_dot*w32 + (9/200)*length*length_dot*mu*x_tug_dot*w13 - (9/200)*a_root*length*length_dot*mu*theta_tug_dot*w62,
        w140*w255 - (w81 + (7/200)*a_root*mu*w22*w41)*w72 - w82*w256 - (w147 + (21/2000)*length_dot*mu*phi_1_dot*w22)*w113 - (w85 + (21/2000)*length_dot*mu*phi_2_dot*w22)*w157 - (w89 + (21/2000)*length_dot*mu*phi_3_dot*w22)*w182 - (w94 + (21/2000)*length_dot*mu*phi_4_dot*w22)*w205 - (w99 + (21/2000)*length_dot*mu*phi_5_dot*w22)*w225 - (w104 + (21/2000)*length_dot*mu*phi_6_dot*w22)*w242 - w115*w258 - w120*w260 - (-(7/2000)*mu*w124*w39 + w162 + w261)*w133 - (-(7/2000)*mu*w124*w37 + w192 + w261)*w166 - (-(7/2000)*mu*w124*w24 + w211 + w261)*w190 - (-(7/2000)*mu*w124*w35 + w231 + w261)*w214 - (-(7/2000)*mu*w124*w33 + w248 + w261)*w233 - (-(7/2000)*mu*w124*w31 + w262 + w261)*w249 - w136*w263 - w138*w264 - 10*D_bend*w79*w252 - 10*EJ*w79*w253 + 10*D_bend*w79*w265 + 10*EJ*w79*w266 - (1/50)*length*length_dot*m_debris*phi_7_dot - (1/100)*length_dot*mu*phi_7_dot*w22 - (7/200)*length*length_dot*mu*y_tug_dot*w30 + (7/200)*length*length_dot*mu*x_tug_dot*w15 - (7/200)*a_root*length*length_dot*mu*theta_tug_dot*w64,
        w140*w268 - (w81 + (1/40)*a_root*mu*w22*w41)*w69 - w82*w269 - (w147 + (3/400)*length_dot*mu*phi_1_dot*w22)*w118 - (w85 + (3/400)*length_dot*mu*phi_2_dot*w22)*w159 - (w89 + (3/400)*length_dot*mu*phi_3_dot*w22)*w184 - (w94 + (3/400)*length_dot*mu*phi_4_dot*w22)*w207 - (w99 + (3/400)*length_dot*mu*phi_5_dot*w22)*w227 - (w104 + (3/400)*length_dot*mu*phi_6_dot*w22)*w244 - (w109 + (3/400)*length_dot*mu*phi_7_dot*w22)*w258 - w120*w271 - w136*w272 - (w162 - (1/400)*mu*w124*w39 + w273)*w139 - (w192 - (1/400)*mu*w124*w37 + w273)*w169 - (w211 - (1/400)*mu*w124*w24 + w273)*w194 - (w231 - (1/400)*mu*w124*w35 + w273)*w216 - (w248 - (1/400)*mu*w124*w33 + w273)*w235 - (w262 - (1/400)*mu*w124*w31 + w273)*w251 - (w274 - (1/400)*mu*w124*w29 + w273)*w264 - 10*D_bend*w79*w265 - 10*EJ*w79*w266 + 10*D_bend*w79*w275 + 10*EJ*w79*w276 - (7/1000)*length_dot*mu*phi_8_dot*w22 - (1/50)*length*length_dot*m_debris*phi_8_dot - (1/40)*length*length_dot*mu*y_tug_dot*w23 + (1/40)*length*length_dot*mu*x_tug_dot*w17 - (1/40)*a_root*length*length_dot*mu*theta_tug_dot*w66,
        w140*w278 - (w81 + (3/200)*a_root*mu*w22*w41)*w71 - w82*w279 - (w147 + (9/2000)*length_dot*mu*phi_1_dot*w22)*w123 - (w85 + (9/2000)*length_dot*mu*phi_2_dot*w22)*w161 - (w89 + (9/2000)*length_dot*mu*phi_3_dot*w22)*w186 - (w94 + (9/2000)*length_dot*mu*phi_4_dot*w22)*w209 - (w99 + (9/2000)*length_dot*mu*phi_5_dot*w22)*w229 - (w104 + (9/2000)*length_dot*mu*phi_6_dot*w22)*w246 - (w109 + (9/2000)*length_dot*mu*phi_7_dot*w22)*w260 - (w114 + (9/2000)*length_dot*mu*phi_8_dot*w22)*w271 - (-(3/2000)*mu*w124*w39 + w162 + w280)*w137 - (-(3/2000)*mu*w124*w37 + w192 + w280)*w168 - (-(3/2000)*mu*w124*w24 + w211 + w280)*w193 - (-(3/2000)*mu*w124*w35 + w231 + w280)*w215 - (-(3/2000)*mu*w124*w33 + w248 + w280)*w234 - (-(3/2000)*mu*w124*w31 + w262 + w280)*w250 - (-(3/2000)*mu*w124*w29 + w274 + w280)*w263 - (-(3/2000)*mu*w124*w21 + w281 + w280)*w272 - 10*D_bend*w79*w275 - 10*EJ*w79*w276 + 10*D_bend*w79*w282 + 10*EJ*w79*w277 - (1/50)*length*length_dot*m_debris*phi_9_dot - (1/250)*length_dot*mu*phi_9_dot*w22 - (3/200)*length*length_dot*mu*y_tug_dot*w28 + (3/200)*length*length_dot*mu*x_tug_dot*w19 - (3/200)*a_root*length*length_dot*mu*theta_tug_dot*w68,
        (w192 - (1/2000)*mu*w124*w37 + w283 - (1/10)*d_throat*length*m_debris*w37)*w145 + (w211 - (1/2000)*mu*w124*w24 + w283 - (1/10)*d_throat*length*m_debris*w24)*w173 + (w231 - (1/2000)*mu*w124*w35 + w283 - (1/10)*d_throat*length*m_debris*w35)*w198 + (w248 - (1/2000)*mu*w124*w33 + w283 - (1/10)*d_throat*length*m_debris*w33)*w220 + (w262 - (1/2000)*mu*w124*w31 + w283 - (1/10)*d_throat*length*m_debris*w31)*w239 + (w274 - (1/2000)*mu*w124*w29 + w283 - (1/10)*d_throat*length*m_debris*w29)*w255 + (w281 - (1/2000)*mu*w124*w21 + w283 - (1/10)*d_throat*length*m_debris*w21)*w268 + (-(1/100)*m_debris*w22*w27 - (1/2000)*mu*w124*w27 + w283 - (1/10)*d_throat*length*m_debris*w27)*w278 - (a_root*d_throat*m_debris*w41 + w81 + (1/200)*a_root*mu*w22*w41)*w78 - ((1/5)*d_throat*length_dot*m_debris*phi_1_dot + w147 + (3/2000)*length_dot*mu*phi_1_dot*w22)*w84 - ((1/5)*d_throat*length_dot*m_debris*phi_2_dot + w85 + (3/2000)*length_dot*mu*phi_2_dot*w22)*w146 - ((1/5)*d_throat*length_dot*m_debris*phi_3_dot + w89 + (3/2000)*length_dot*mu*phi_3_dot*w22)*w174 - ((1/5)*d_throat*length_dot*m_debris*phi_4_dot + w94 + (3/2000)*length_dot*mu*phi_4_dot*w22)*w199 - ((1/5)*d_throat*length_dot*m_debris*phi_5_dot + w99 + (3/2000)*length_dot*mu*phi_5_dot*w22)*w221 - ((1/5)*d_throat*length_dot*m_debris*phi_6_dot + w104 + (3/2000)*length_dot*mu*phi_6_dot*w22)*w240 - ((1/5)*d_throat*length_dot*m_debris*phi_7_dot + w109 + (3/2000)*length_dot*mu*phi_7_dot*w22)*w256 - ((1/5)*d_throat*length_dot*m_debris*phi_8_dot + w114 + (3/2000)*length_dot*mu*phi_8_dot*w22)*w269 - ((1/5)*d_throat*length_dot*m_debris*phi_9_dot + w119 + (3/2000)*length_dot*mu*phi_9_dot*w22)*w279 - (w162 - (1/2000)*mu*w124*w39 + w283 - (1/10)*d_throat*length*m_debris*w39)*w141 - 10*D_bend*w79*w282 - 10*EJ*w79*w277 - (1/5)*d_throat*length_dot*m_debris*phi_10_dot - (1/50)*length*length_dot*m_debris*phi_10_dot - (1/1000)*length_dot*mu*phi_10_dot*w22 - (1/200)*length*length_dot*mu*y_tug_dot*w46 + (1/200)*length*length_dot*mu*x_tug_dot*w1 - (1/200)*a_root*length*length_dot*mu*theta_tug_dot*w50,
        w79*(5*EJ*w79*(w51**2) + 5*EJ*w79*(w277**2) + 5*EJ*w79*(w143**2) + 5*EJ*w79*(w171**2) + 5*EJ*w79*(w196**2) + 5*EJ*w79*(w218**2) + 5*EJ*w79*(w237**2) + 5*EJ*w79*(w253**2) + 5*EJ*w79*(w266**2) + 5*EJ*w79*(w276**2)) + (w284 + w285 - (3/2000)*length*length_dot*mu*phi_2_dot + w286)*w145 + (w287 + w285 - (3/2000)*length*length_dot*mu*phi_3_dot + w286)*w173 + (w288 + w285 - (3/2000)*length*length_dot*mu*phi_4_dot + w286)*w198 + (w289 + w285 - (3/2000)*length*length_dot*mu*phi_5_dot + w286)*w220 + (w290 + w285 - (3/2000)*length*length_dot*mu*phi_6_dot + w286)*w239 + (w291 + w285 - (3/2000)*length*length_dot*mu*phi_7_dot + w286)*w255 + (w292 + w285 - (3/2000)*length*length_dot*mu*phi_8_dot + w286)*w268 + (-(1/50)*length_dot*m_debris*phi_9_dot + w285 - (3/2000)*length*length_dot*mu*phi_9_dot + w286)*w278 - (w293 - (19/200)*a_root*length*mu*w41)*w52 - (w293 - (17/200)*a_root*length*mu*w41)*w54 - (w293 - (13/200)*a_root*length*mu*w41)*w58 - (w293 - (11/200)*a_root*length*mu*w41)*w60 - (w293 - (9/200)*a_root*length*mu*w41)*w62 - (w293 - (7/200)*a_root*length*mu*w41)*w64 - (w293 - (3/40)*a_root*length*mu*w41)*w56 - (w293 - (3/200)*a_root*length*mu*w41)*w68 - (w293 - (1/40)*a_root*length*mu*w41)*w66 - (w293 - (1/200)*a_root*length*mu*w41)*w50 - (w294 + w285 - (3/2000)*length*length_dot*mu*phi_1_dot + w286)*w141 - (w294 + (1/50)*length_dot*m_debris*phi_2_dot - (51/2000)*length*length_dot*mu*phi_1_dot + (51/2000)*length*length_dot*mu*phi_2_dot)*w125 - (w294 + w295 - (9/400)*length*length_dot*mu*phi_1_dot + w296)*w135 - (w294 + w297 - (39/2000)*length*length_dot*mu*phi_1_dot + w298)*w127 - (w294 + w299 - (33/2000)*length*length_dot*mu*phi_1_dot + w300)*w129 - (w294 + w301 - (27/2000)*length*length_dot*mu*phi_1_dot + w302)*w131 - (w294 + w303 - (21/2000)*length*length_dot*mu*phi_1_dot + w304)*w133 - (w294 + w305 - (3/400)*length*length_dot*mu*phi_1_dot + w306)*w139 - (w294 + w307 - (9/2000)*length*length_dot*mu*phi_1_dot + w308)*w137 - (w284 + w295 - (9/400)*length*length_dot*mu*phi_2_dot + w296)*w167 - (w284 + w297 - (39/2000)*length*length_dot*mu*phi_2_dot + w298)*w163 - (w284 + w299 - (33/2000)*length*length_dot*mu*phi_2_dot + w300)*w164 - (w284 + w301 - (27/2000)*length*length_dot*mu*phi_2_dot + w302)*w165 - (w284 + w303 - (21/2000)*length*length_dot*mu*phi_2_dot + w304)*w166 - (w284 + w305 - (3/400)*length*length_dot*mu*phi_2_dot + w306)*w169 - (w284 + w307 - (9/2000)*length*length_dot*mu*phi_2_dot + w308)*w168 - (w287 + w297 - (39/2000)*length*length_dot*mu*phi_3_dot + w298)*w187 - (w287 + w299 - (33/2000)*length*length_dot*mu*phi_3_dot + w300)*w188 - (w287 + w301 - (27/2000)*length*length_dot*mu*phi_3_dot + w302)*w189 - (w287 + w303 - (21/2000)*length*length_dot*mu*phi_3_dot + w304)*w190 - (w287 + w305 - (3/400)*length*length_dot*mu*phi_3_dot + w306)*w194 - (w287 + w307 - (9/2000)*length*length_dot*mu*phi_3_dot + w308)*w193 - (w288 + w299 - (33/2000)*length*length_dot*mu*phi_4_dot + w300)*w212 - (w288 + w301 - (27/2000)*length*length_dot*mu*phi_4_dot + w302)*w213 - (w288 + w303 - (21/2000)*length*length_dot*mu*phi_4_dot + w304)*w214 - (w288 + w305 - (3/400)*length*length_dot*mu*phi_4_dot + w306)*w216 - (w288 + w307 - (9/2000)*length*length_dot*mu*phi_4_dot + w308)*w215 - (w289 + w301 - (27/2000)*length*length_dot*mu*phi_5_dot + w302)*w232 - (w289 + w303 - (21/2000)*length*length_dot*mu*phi_5_dot + w304)*w233 - (w289 + w305 - (3/400)*length*length_dot*mu*phi_5_dot + w306)*w235 - (w289 + w307 - (9/2000)*length*length_dot*mu*phi_5_dot + w308)*w234 - (w290 + w303 - (21/2000)*length*length_dot*mu*phi_6_dot + w304)*w249 - (w290 + w305 - (3/400)*length*length_dot*mu*phi_6_dot + w306)*w251 - (w290 + w307 - (9/2000)*length*length_dot*mu*phi_6_dot + w308)*w250 - (w291 + w305 - (3/400)*length*length_dot*mu*phi_7_dot + w306)*w264 - (w291 + w307 - (9/2000)*length*length_dot*mu*phi_7_dot + w308)*w263 - (w292 + w307 - (9/2000)*length*length_dot*mu*phi_8_dot + w308)*w272 - (w44 + w309 + w310 - (1/400)*mu*w22*w39 + w311)*w118 - (w44 + w312 + w310 - (1/400)*mu*w22*w37 + w311)*w159 - (w44 + w313 + w310 - (1/400)*mu*w22*w24 + w311)*w184 - (w44 + w314 + w310 - (1/400)*mu*w22*w35 + w311)*w207 - (w44 + w315 + w310 - (1/400)*mu*w22*w33 + w311)*w227 - (w44 + w316 + w310 - (1/400)*mu*w22*w31 + w311)*w244 - (w44 + w317 + w310 - (1/400)*mu*w22*w29 + w311)*w258 - (w26 - (3/400)*mu*w22*w39 + w318 + w309 + w313)*w93 - (w26 - (3/400)*mu*w22*w37 + w318 + w312 + w313)*w149 - (w319 - (3/2000)*mu*w22*w39 + w320 + w309 + w321)*w123 - (w319 - (3/2000)*mu*w22*w37 + w320 + w312 + w321)*w161 - (w319 - (3/2000)*mu*w22*w24 + w320 + w313 + w321)*w186 - (w319 - (3/2000)*mu*w22*w35 + w320 + w314 + w321)*w209 - (w319 - (3/2000)*mu*w22*w33 + w320 + w315 + w321)*w229 - (w319 - (3/2000)*mu*w22*w31 + w320 + w316 + w321)*w246 - (w319 - (3/2000)*mu*w22*w29 + w320 + w317 + w321)*w260 - (w319 - (3/2000)*mu*w22*w21 + w320 + w310 + w321)*w271 - (w322 - (7/2000)*mu*w22*w39 + w323 + w309 + w317)*w113 - (w322 - (7/2000)*mu*w22*w37 + w323 + w312 + w317)*w157 - (w322 - (7/2000)*mu*w22*w24 + w323 + w313 + w317)*w182 - (w322 - (7/2000)*mu*w22*w35 + w323 + w314 + w317)*w205 - (w322 - (7/2000)*mu*w22*w33 + w323 + w315 + w317)*w225 - (w322 - (7/2000)*mu*w22*w31 + w323 + w316 + w317)*w242 - (w324 - (9/2000)*mu*w22*w39 + w325 + w309 + w316)*w108 - (w324 - (9/2000)*mu*w22*w37 + w325 + w312 + w316)*w155 - (w324 - (9/2000)*mu*w22*w24 + w325 + w313 + w316)*w180 - (w324 - (9/2000)*mu*w22*w35 + w325 + w314 + w316)*w203 - (w324 - (9/2000)*mu*w22*w33 + w325 + w315 + w316)*w223 - (w326 - (11/2000)*mu*w22*w39 + w327 + w309 + w315)*w103 - (w326 - (11/2000)*mu*w22*w37 + w327 + w312 + w315)*w153 - (w326 - (11/2000)*mu*w22*w24 + w327 + w313 + w315)*w178 - (w326 - (11/2000)*mu*w22*w35 + w327 + w314 + w315)*w201 - (w328 - (13/2000)*mu*w22*w39 + w329 + w309 + w314)*w98 - (w328 - (13/2000)*mu*w22*w37 + w329 + w312 + w314)*w151 - (w328 - (13/2000)*mu*w22*w24 + w329 + w313 + w314)*w176 - ((17/1000)*mu*w20 - (17/2000)*mu*w22*w39 - (17/2000)*mu*w22*w37 + w309 + w312)*w88 - (w330 + w331 + w332 + w309 + w333 - (1/2000)*mu*w22*w39)*w84 - (w330 + w331 + w332 + w312 + w333 - (1/2000)*mu*w22*w37)*w146 - (w330 + w331 + w332 + w313 + w333 - (1/2000)*mu*w22*w24)*w174 - (w330 + w331 + w332 + w314 + w333 - (1/2000)*mu*w22*w35)*w199 - (w330 + w331 + w332 + w315 + w333 - (1/2000)*mu*w22*w33)*w221 - (w330 + w331 + w332 + w316 + w333 - (1/2000)*mu*w22*w31)*w240 - (w330 + w331 + w332 + w317 + w333 - (1/2000)*mu*w22*w29)*w256 - (w330 + w331 + w332 + w310 + w333 - (1/2000)*mu*w22*w21)*w269 - (w330 + w331 + w332 + w321 + w333 - (1/2000)*mu*w22*w27)*w279 - (19/400)*mu*w20 - (1/2)*mu*(w334 + w335 + w336 + w337 + w338) + (1/20)*mu*(w334 + w335 + (1/400)*w20 + w336 + (w339 + (1/10)*length*phi_1_dot*y_tug_dot)*w40 - (w340 + (1/10)*length*phi_1_dot*x_tug_dot)*w3 + (1/400)*w22*w39 + w337 + w338 + (1/10)*a_root*length_dot*theta_tug_dot*w77 + (1/10)*a_root*length*phi_1_dot*theta_tug_dot*w52) + (1/20)*mu*(w334 + w335 + (1/80)*w20 + w336 + (w341 + (1/100)*phi_1_dot*phi_2_dot*w22)*w88 + w343 + (w339 + (1/10)*length*phi_2_dot*y_tug_dot)*w38 + (w344 + (1/100)*length*length_dot*phi_2_dot)*w125 + w346 - (w340 + (1/10)*length*phi_2_dot*x_tug_dot)*w5 + w347 + (1/400)*w22*w37 + w337 + w338 + w348 + (1/10)*a_root*length_dot*theta_tug_dot*w76 + w349 + (1/10)*a_root*length*phi_2_dot*theta_tug_dot*w54) + (1/20)*mu*(w334 + w335 + (9/400)*w20 + w336 + w351 + (w341 + (1/100)*phi_1_dot*phi_3_dot*w22)*w93 + (w341 + (1/100)*phi_2_dot*phi_3_dot*w22)*w149 + w343 + w352 + (w339 + (1/10)*length*phi_3_dot*y_tug_dot)*w25 + w354 + (w344 + w355)*w135 + (w356 + w355)*w167 + w346 + w357 - (w340 + (1/10)*length*phi_3_dot*x_tug_dot)*w7 + w347 + w358 + (1/400)*w22*w24 + w337 + w338 + w348 + w359 + (1/10)*a_root*length_dot*theta_tug_dot*w70 + w349 + w360 + (1/10)*a_root*length*phi_3_dot*theta_tug_dot*w56) + (1/20)*mu*(w334 + w335 + (13/400)*w20 + w336 + w351 + w361 + w362 + (w341 + (1/100)*phi_1_dot*phi_4_dot*w22)*w98 + (w341 + (1/100)*phi_2_dot*phi_4_dot*w22)*w151 + (w341 + (1/100)*phi_3_dot*phi_4_dot*w22)*w176 + w343 + w352 + w363 + (w339 + (1/10)*length*phi_4_dot*y_tug_dot)*w36 + w354 + w365 + w367 + (w344 + w368)*w127 + (w356 + w368)*w163 + (w369 + w368)*w187 + w346 + w357 + w370 - (w340 + (1/10)*length*phi_4_dot*x_tug_dot)*w9 + w347 + w358 + w371 + (1/400)*w22*w35 + w337 + w338 + w348 + w359 + w372 + (1/10)*a_root*length_dot*theta_tug_dot*w75 + w349 + w360 + w373 + (1/10)*a_root*length*phi_4_dot*theta_tug_dot*w58) + (1/20)*mu*(w334 + w335 + (17/400)*w20 + w336 + w351 + w361 + w374 + w362 + w375 + w376 + (w341 + (1/100)*phi_1_dot*phi_5_dot*w22)*w103 + (w341 + (1/100)*phi_2_dot*phi_5_dot*w22)*w153 + (w341 + (1/100)*phi_3_dot*phi_5_dot*w22)*w178 + (w341 + (1/100)*phi_4_dot*phi_5_dot*w22)*w201 + w343 + w352 + w363 + w377 + (w339 + (1/10)*length*phi_5_dot*y_tug_dot)*w34 + w354 + w365 + w379 + w367 + w380 + w382 + (w344 + w383)*w129 + (w356 + w383)*w164 + (w369 + w383)*w188 + (w384 + w383)*w212 + w346 + w357 + w370 + w385 - (w340 + (1/10)*length*phi_5_dot*x_tug_dot)*w11 + w347 + w358 + w371 + w386 + (1/400)*w22*w33 + w337 + w338 + w348 + w359 + w372 + w387 + (1/10)*a_root*length_dot*theta_tug_dot*w74 + w349 + w360 + w373 + w388 + (1/10)*a_root*length*phi_5_dot*theta_tug_dot*w60) + (1/20)*mu*(w334 + w335 + (21/400)*w20 + w336 + w351 + w361 + w374 + w389 + w362 + w375 + w390 + w376 + w391 + w392 + (w341 + (1/100)*phi_1_dot*phi_6_dot*w22)*w108 + (w341 + (1/100)*phi_2_dot*phi_6_dot*w22)*w155 + (w341 + (1/100)*phi_3_dot*phi_6_dot*w22)*w180 + (w341 + (1/100)*phi_4_dot*phi_6_dot*w22)*w203 + (w341 + (1/100)*phi_5_dot*phi_6_dot*w22)*w223 + w343 + w352 + w363 + w377 + w393 + (w339 + (1/10)*length*phi_6_dot*y_tug_dot)*w32 + w354 + w365 + w379 + w395 + w367 + w380 + w396 + w382 + w397 + w399 + (w344 + w400)*w131 + (w356 + w400)*w165 + (w369 + w400)*w189 + (w384 + w400)*w213 + (w401 + w400)*w232 + w346 + w357 + w370 + w385 + w402 - (w340 + (1/10)*length*phi_6_dot*x_tug_dot)*w13 + w347 + w358 + w371 + w386 + w403 + (1/400)*w22*w31 + w337 + w338 + w348 + w359 + w372 + w387 + w404 + (1/10)*a_root*length_dot*theta_tug_dot*w73 + w349 + w360 + w373 + w388 + w405 + (1/10)*a_root*length*phi_6_dot*theta_tug_dot*w62) + (1/20)*mu*(w334 + w335 + (1/16)*w20 + w336 + w351 + w361 + w374 + w389 + w406 + w362 + w375 + w390 + w407 + w376 + w391 + w408 + w392 + w409 + w410 + (w341 + (1/100)*phi_1_dot*phi_7_dot*w22)*w113 + (w341 + (1/100)*phi_2_dot*phi_7_dot*w22)*w157 + (w341 + (1/100)*phi_3_dot*phi_7_dot*w22)*w182 + (w341 + (1/100)*phi_4_dot*phi_7_dot*w22)*w205 + (w341 + (1/100)*phi_5_dot*phi_7_dot*w22)*w225 + (w341 + (1/100)*phi_6_dot*phi_7_dot*w22)*w242 + w343 + w352 + w363 + w377 + w393 + w411 + (w339 + (1/10)*length*phi_7_dot*y_tug_dot)*w30 + w354 + w365 + w379 + w395 + w413 + w367 + w380 + w396 + w414 + w382 + w397 + w415 + w399 + w416 + w418 + (w344 + w419)*w133 + (w356 + w419)*w166 + (w369 + w419)*w190 + (w384 + w419)*w214 + (w401 + w419)*w233 + (w420 + w419)*w249 + w346 + w357 + w370 + w385 + w402 + w421 - (w340 + (1/10)*length*phi_7_dot*x_tug_dot)*w15 + w347 + w358 + w371 + w386 + w403 + w422 + (1/400)*w22*w29 + w337 + w338 + w348 + w359 + w372 + w387 + w404 + w423 + (1/10)*a_root*length_dot*theta_tug_dot*w72 + w349 + w360 + w373 + w388 + w405 + w424 + (1/10)*a_root*length*phi_7_dot*theta_tug_dot*w64) + (1/20)*mu*(w334 + w335 + (29/400)*w20 + w336 + w351 + w361 + w374 + w389 + w406 + w425 + w362 + w375 + w390 + w407 + w426 + w376 + w391 + w408 + w427 + w392 + w409 + w428 + w410 + w429 + w430 + (w341 + (1/100)*phi_1_dot*phi_8_dot*w22)*w118 + (w341 + (1/100)*phi_2_dot*phi_8_dot*w22)*w159 + (w341 + (1/100)*phi_3_dot*phi_8_dot*w22)*w184 + (w341 + (1/100)*phi_4_dot*phi_8_dot*w22)*w207 + (w341 + (1/100)*phi_5_dot*phi_8_dot*w22)*w227 + (w341 + (1/100)*phi_6_dot*phi_8_dot*w22)*w244 + (w341 + (1/100)*phi_7_dot*phi_8_dot*w22)*w258 + w343 + w352 + w363 + w377 + w393 + w411 + w431 + (w339 + (1/10)*length*phi_8_dot*y_tug_dot)*w23 + w354 + w365 + w379 + w395 + w413 + w433 + w367 + w380 + w396 + w414 + w434 + w382 + w397 + w415 + w435 + w399 + w416 + w436 + w418 + w437 + w439 + (w344 + w440)*w139 + (w356 + w440)*w169 + (w369 + w440)*w194 + (w384 + w440)*w216 + (w401 + w440)*w235 + (w420 + w440)*w251 + (w441 + w440)*w264 + w346 + w357 + w370 + w385 + w402 + w421 + w442 - (w340 + (1/10)*length*phi_8_dot*x_tug_dot)*w17 + w347 + w358 + w371 + w386 + w403 + w422 + w443 + (1/400)*w22*w21 + w337 + w338 + w348 + w359 + w372 + w387 + w404 + w423 + w444 + (1/10)*a_root*length_dot*theta_tug_dot*w69 + w349 + w360 + w373 + w388 + w405 + w424 + w445 + (1/10)*a_root*length*phi_8_dot*theta_tug_dot*w66) + (1/20)*mu*(w334 + w335 + (33/400)*w20 + w336 + w351 + w361 + w374 + w389 + w406 + w425 + w446 + w362 + w375 + w390 + w407 + w426 + w447 + w376 + w391 + w408 + w427 + w448 + w392 + w409 + w428 + w449 + w410 + w429 + w450 + w430 + w451 + w452 + (w341 + (1/100)*phi_1_dot*phi_9_dot*w22)*w123 + (w341 + (1/100)*phi_2_dot*phi_9_dot*w22)*w161 + (w341 + (1/100)*phi_3_dot*phi_9_dot*w22)*w186 + (w341 + (1/100)*phi_4_dot*phi_9_dot*w22)*w209 + (w341 + (1/100)*phi_5_dot*phi_9_dot*w22)*w229 + (w341 + (1/100)*phi_6_dot*phi_9_dot*w22)*w246 + (w341 + (1/100)*phi_7_dot*phi_9_dot*w22)*w260 + (w341 + (1/100)*phi_8_dot*phi_9_dot*w22)*w271 + w343 + w352 + w363 + w377 + w393 + w411 + w431 + w453 + (w339 + (1/10)*length*phi_9_dot*y_tug_dot)*w28 + w354 + w365 + w379 + w395 + w413 + w433 + w455 + w367 + w380 + w396 + w414 + w434 + w456 + w382 + w397 + w415 + w435 + w457 + w399 + w416 + w436 + w458 + w418 + w437 + w459 + w439 + w460 + w462 + (w344 + w463)*w137 + (w356 + w463)*w168 + (w369 + w463)*w193 + (w384 + w463)*w215 + (w401 + w463)*w234 + (w420 + w463)*w250 + (w441 + w463)*w263 + (w464 + w463)*w272 + w346 + w357 + w370 + w385 + w402 + w421 + w442 + w465 - (w340 + (1/10)*length*phi_9_dot*x_tug_dot)*w19 + w347 + w358 + w371 + w386 + w403 + w422 + w443 + w466 + (1/400)*w22*w27 + w337 + w338 + w348 + w359 + w372 + w387 + w404 + w423 + w444 + w467 + (1/10)*a_root*length_dot*theta_tug_dot*w71 + w349 + w360 + w373 + w388 + w405 + w424 + w445 + w468 + (1/10)*a_root*length*phi_9_dot*theta_tug_dot*w68) + (1/20)*mu*(w334 + w335 + (37/400)*w20 + w336 + w351 + w361 + w374 + w389 + w406 + w425 + w446 + (w350 + (1/50)*phi_1_dot*phi_9_dot*w22)*w123 + w362 + w375 + w390 + w407 + w426 + w447 + (w350 + (1/50)*phi_2_dot*phi_9_dot*w22)*w161 + w376 + w391 + w408 + w427 + w448 + (w350 + (1/50)*phi_3_dot*phi_9_dot*w22)*w186 + w392 + w409 + w428 + w449 + (w350 + (1/50)*phi_4_dot*phi_9_dot*w22)*w209 + w410 + w429 + w450 + (w350 + (1/50)*phi_5_dot*phi_9_dot*w22)*w229 + w430 + w451 + (w350 + (1/50)*phi_6_dot*phi_9_dot*w22)*w246 + w452 + (w350 + (1/50)*phi_7_dot*phi_9_dot*w22)*w260 + (w350 + (1/50)*phi_8_dot*phi_9_dot*w22)*w271 + (w341 + (1/100)*phi_10_dot*phi_1_dot*w22)*w84 + (w341 + (1/100)*phi_10_dot*phi_2_dot*w22)*w146 + (w341 + (1/100)*phi_10_dot*phi_3_dot*w22)*w174 + (w341 + (1/100)*phi_10_dot*phi_4_dot*w22)*w199 + (w341 + (1/100)*phi_10_dot*phi_5_dot*w22)*w221 + (w341 + (1/100)*phi_10_dot*phi_6_dot*w22)*w240 + (w341 + (1/100)*phi_10_dot*phi_7_dot*w22)*w256 + (w341 + (1/100)*phi_10_dot*phi_8_dot*w22)*w269 + (w341 + (1/100)*phi_10_dot*phi_9_dot*w22)*w279 + w343 + w352 + w363 + w377 + w393 + w411 + w431 + w453 + (w342 + (1/5)*length*phi_9_dot*y_tug_dot)*w28 + (w339 + (1/10)*length*phi_10_dot*y_tug_dot)*w46 + w354 + w365 + w379 + w395 + w413 + w433 + w455 + (w353 + w469)*w137 + w367 + w380 + w396 + w414 + w434 + w456 + (w366 + w469)*w168 + w382 + w397 + w415 + w435 + w457 + (w381 + w469)*w193 + w399 + w416 + w436 + w458 + (w398 + w469)*w215 + w418 + w437 + w459 + (w417 + w469)*w234 + w439 + w460 + (w438 + w469)*w250 + w462 + (w461 + w469)*w263 + (-(1/50)*length*length_dot*phi_8_dot + w469)*w272 + (w344 + w470)*w141 + w346 + w357 + w370 + w385 + w402 + w421 + w442 + w465 - (w345 + (1/5)*length*phi_9_dot*x_tug_dot)*w19 - (w340 + (1/10)*length*phi_10_dot*x_tug_dot)*w1 - (w356 + w470)*w145 - (w369 + w470)*w173 - (w384 + w470)*w198 - (w401 + w470)*w220 - (w420 + w470)*w239 - (w441 + w470)*w255 - (w464 + w470)*w268 - (-(1/100)*length*length_dot*phi_9_dot + w470)*w278 + w347 + w358 + w371 + w386 + w403 + w422 + w443 + w466 + (1/100)*w22*w27 + (1/400)*w22*w45 + w337 + w338 + w348 + w359 + w372 + w387 + w404 + w423 + w444 + w467 + (1/5)*a_root*length_dot*theta_tug_dot*w71 + (1/10)*a_root*length_dot*theta_tug_dot*w78 + w349 + w360 + w373 + w388 + w405 + w424 + w445 + w468 + (1/5)*a_root*length*phi_9_dot*theta_tug_dot*w68 + (1/10)*a_root*length*phi_10_dot*theta_tug_dot*w50) + (1/10)*d_throat*m_debris*w45 + (1/100)*length*m_debris*w45 + (1/100)*length*m_debris*w39 + (1/100)*length*m_debris*w37 + (1/100)*length*m_debris*w24 + (1/100)*length*m_debris*w35 + (1/100)*length*m_debris*w33 + (1/100)*length*m_debris*w31 + (1/100)*length*m_debris*w29 + (1/100)*length*m_debris*w21 + (1/100)*length*m_debris*w27 + (3/320)*mu*w22*w39 + (3/8000)*mu*w22*w45 + (7/1600)*mu*w22*w31 + (11/8000)*mu*w22*w27 + (19/8000)*mu*w22*w21 + (27/8000)*mu*w22*w29 + (43/8000)*mu*w22*w33 + (51/8000)*mu*w22*w35 + (59/8000)*mu*w22*w24 + (67/8000)*mu*w22*w37 - (19/200)*length_dot*mu*x_tug_dot*w40 - (19/200)*length_dot*mu*y_tug_dot*w3 - (17/200)*length_dot*mu*x_tug_dot*w38 - (17/200)*length_dot*mu*y_tug_dot*w5 - (13/200)*length_dot*mu*x_tug_dot*w36 - (13/200)*length_dot*mu*y_tug_dot*w9 - (11/200)*length_dot*mu*x_tug_dot*w34 - (11/200)*length_dot*mu*y_tug_dot*w11 - (9/200)*length_dot*mu*x_tug_dot*w32 - (9/200)*length_dot*mu*y_tug_dot*w13 - (7/200)*length_dot*mu*x_tug_dot*w30 - (7/200)*length_dot*mu*y_tug_dot*w15 - (3/40)*length_dot*mu*x_tug_dot*w25 - (3/40)*length_dot*mu*y_tug_dot*w7 - (3/200)*length_dot*mu*x_tug_dot*w28 - (3/200)*length_dot*mu*y_tug_dot*w19 - (1/40)*length_dot*mu*x_tug_dot*w23 - (1/40)*length_dot*mu*y_tug_dot*w17 - (1/200)*length_dot*mu*x_tug_dot*w46 - (1/200)*length_dot*mu*y_tug_dot*w1 - (19/200)*a_root*length_dot*mu*theta_tug_dot*w77 - (17/200)*a_root*length_dot*mu*theta_tug_dot*w76 - (13/200)*a_root*length_dot*mu*theta_tug_dot*w75 - (11/200)*a_root*length_dot*mu*theta_tug_dot*w74 - (9/200)*a_root*length_dot*mu*theta_tug_dot*w73 - (7/200)*a_root*length_dot*mu*theta_tug_dot*w72 - (3/40)*a_root*length_dot*mu*theta_tug_dot*w70 - (3/200)*a_root*length_dot*mu*theta_tug_dot*w71 - (1/40)*a_root*length_dot*mu*theta_tug_dot*w69 - (1/200)*a_root*length_dot*mu*theta_tug_dot*w78,
    ))
    return ca.Function("forces", [q, qd, p], [out_F], ["q", "qd", "p"], ["F"])


def energy():
    """
    Kinetic, elastic (joint springs) and contact penalty energy [J].
    """
    q = ca.SX.sym("q", 14)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, phi_4, phi_5, phi_6, phi_7, phi_8, phi_9, phi_10, length = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 14)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, phi_4_dot, phi_5_dot, phi_6_dot, phi_7_dot, phi_8_dot, phi_9_dot, phi_10_dot, length_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = (1/10)*m_debris
    w1 = (1/50)*m_debris
    w2 = (1/200)*length*mu
    w3 = w1 + w2
    w4 = -phi_8
    w5 = phi_1 + w4
    w6 = ca.cos(w5)
    w7 = phi_2 + w4
    w8 = ca.cos(w7)
    w9 = phi_3 + w4
    w10 = ca.cos(w9)
    w11 = phi_4 + w4
    w12 = ca.cos(w11)
    w13 = phi_5 + w4
    w14 = ca.cos(w13)
    w15 = phi_6 + w4
    w16 = ca.cos(w15)
    w17 = phi_7 + w4
    w18 = ca.cos(w17)
    w19 = w1 + (1/1000)*length*mu
    w20 = phi_1 - phi_10
    w21 = ca.cos(w20)
    w22 = -phi_2
    w23 = phi_10 + w22
    w24 = ca.cos(w23)
    w25 = -phi_3
    w26 = phi_10 + w25
    w27 = ca.cos(w26)
    w28 = -phi_4
    w29 = phi_10 + w28
    w30 = ca.cos(w29)
    w31 = -phi_5
    w32 = phi_10 + w31
    w33 = ca.cos(w32)
    w34 = -phi_6
    w35 = phi_10 + w34
    w36 = ca.cos(w35)
    w37 = -phi_7
    w38 = phi_10 + w37
    w39 = ca.cos(w38)
    w40 = phi_10 + w4
    w41 = ca.cos(w40)
    w42 = -phi_9
    w43 = phi_10 + w42
    w44 = ca.cos(w43)
    w45 = (3/200)*length*mu
    w46 = w1 + w45
    w47 = phi_1 + w25
    w48 = ca.cos(w47)
    w49 = phi_2 + w25
    w50 = ca.cos(w49)
    w51 = w1 + (3/1000)*length*mu
    w52 = phi_1 + w42
    w53 = ca.cos(w52)
    w54 = phi_2 + w42
    w55 = ca.cos(w54)
    w56 = phi_3 + w42
    w57 = ca.cos(w56)
    w58 = phi_4 + w42
    w59 = ca.cos(w58)
    w60 = phi_5 + w42
    w61 = ca.cos(w60)
    w62 = phi_6 + w42
    w63 = ca.cos(w62)
    w64 = phi_7 + w42
    w65 = ca.cos(w64)
    w66 = phi_8 + w42
    w67 = ca.cos(w66)
    w68 = w1 + (7/1000)*length*mu
    w69 = phi_1 + w37
    w70 = ca.cos(w69)
    w71 = phi_2 + w37
    w72 = ca.cos(w71)
    w73 = phi_3 + w37
    w74 = ca.cos(w73)
    w75 = phi_4 + w37
    w76 = ca.cos(w75)
    w77 = phi_5 + w37
    w78 = ca.cos(w77)
    w79 = phi_6 + w37
    w80 = ca.cos(w79)
    w81 = w1 + (9/1000)*length*mu
    w82 = phi_1 + w34
    w83 = ca.cos(w82)
    w84 = phi_2 + w34
    w85 = ca.cos(w84)
    w86 = phi_3 + w34
    w87 = ca.cos(w86)
    w88 = phi_4 + w34
    w89 = ca.cos(w88)
    w90 = phi_5 + w34
    w91 = ca.cos(w90)
    w92 = w1 + (11/1000)*length*mu
    w93 = phi_1 + w31
    w94 = ca.cos(w93)
    w95 = phi_2 + w31
    w96 = ca.cos(w95)
    w97 = phi_3 + w31
    w98 = ca.cos(w97)
    w99 = phi_4 + w31
    w100 = ca.cos(w99)
    w101 = w1 + (13/1000)*length*mu
    w102 = phi_1 + w28
    w103 = ca.cos(w102)
    w104 = phi_2 + w28
    w105 = ca.cos(w104)
    w106 = phi_3 + w28
    w107 = ca.cos(w106)
    w108 = phi_1 + w22
    w109 = ca.cos(w108)
    w110 = length**2
    w111 = (1/100)*m_debris*w110
    w112 = length**3
    w113 = a_root**2
    w114 = l_probe - length
    w115 = m_debris + m_tug + length*mu + mu*w114
    w116 = (1/100)*length*m_debris
    w117 = (1/10)*d_throat*m_debris + w116 + (1/2000)*mu*w110
    w118 = ca.sin(w20)
    w119 = ca.sin(w23)
    w120 = ca.sin(w26)
    w121 = ca.sin(w29)
    w122 = ca.sin(w32)
    w123 = ca.sin(w35)
    w124 = ca.sin(w38)
    w125 = ca.sin(w40)
    w126 = ca.sin(w43)
    w127 = -(1/100)*length*m_debris
    w128 = ca.sin(w108)
    w129 = -(13/2000)*mu*w110 + w127
    w130 = ca.sin(w102)
    w131 = -(11/2000)*mu*w110 + w127
    w132 = ca.sin(w93)
    w133 = -(9/2000)*mu*w110 + w127
    w134 = ca.sin(w82)
    w135 = -(7/2000)*mu*w110 + w127
    w136 = ca.sin(w69)
    w137 = -(3/400)*mu*w110 + w127
    w138 = ca.sin(w47)
    w139 = -(3/2000)*mu*w110 + w127
    w140 = ca.sin(w52)
    w141 = w127 - (1/400)*mu*w110
    w142 = ca.sin(w5)
    w143 = w127 - (1/2000)*mu*w110
    w144 = ca.sin(w104)
    w145 = ca.sin(w95)
    w146 = ca.sin(w84)
    w147 = ca.sin(w71)
    w148 = ca.sin(w49)
    w149 = ca.sin(w54)
    w150 = ca.sin(w7)
    w151 = ca.sin(w106)
    w152 = ca.sin(w97)
    w153 = ca.sin(w86)
    w154 = ca.sin(w73)
    w155 = ca.sin(w56)
    w156 = ca.sin(w9)
    w157 = w116 + (3/400)*mu*w110
    w158 = ca.sin(w99)
    w159 = ca.sin(w88)
    w160 = ca.sin(w75)
    w161 = ca.sin(w58)
    w162 = ca.sin(w11)
    w163 = w116 + (13/2000)*mu*w110
    w164 = ca.sin(w90)
    w165 = ca.sin(w77)
    w166 = ca.sin(w60)
    w167 = ca.sin(w13)
    w168 = w116 + (11/2000)*mu*w110
    w169 = ca.sin(w79)
    w170 = ca.sin(w62)
    w171 = ca.sin(w15)
    w172 = w116 + (9/2000)*mu*w110
    w173 = ca.sin(w64)
    w174 = ca.sin(w17)
    w175 = w116 + (7/2000)*mu*w110
    w176 = ca.sin(w66)
    w177 = w116 + (1/400)*mu*w110
    w178 = w116 + (3/2000)*mu*w110
    w179 = (1/10)*a_root*m_debris
    w180 = -theta_tug
    w181 = phi_8 + w180
    w182 = phi_10 + w180
    w183 = phi_3 + w180
    w184 = phi_9 + w180
    w185 = phi_7 + w180
    w186 = phi_6 + w180
    w187 = phi_5 + w180
    w188 = phi_4 + w180
    w189 = phi_2 + w180
    w190 = phi_1 + w180
    w191 = ca.cos(phi_8)
    w192 = ca.cos(phi_10)
    w193 = ca.cos(phi_3)
    w194 = ca.cos(phi_9)
    w195 = ca.cos(phi_7)
    w196 = ca.cos(phi_6)
    w197 = ca.cos(phi_5)
    w198 = ca.cos(phi_4)
    w199 = ca.cos(phi_2)
    w200 = ca.cos(phi_1)
    w201 = -(1/10)*m_debris
    w202 = ca.sin(phi_1)
    w203 = ca.sin(phi_2)
    w204 = ca.sin(phi_4)
    w205 = ca.sin(phi_5)
    w206 = ca.sin(phi_6)
    w207 = ca.sin(phi_7)
    w208 = ca.sin(phi_3)
    w209 = ca.sin(phi_9)
    w210 = ca.sin(phi_8)
    w211 = ca.sin(phi_10)
    w212 = w111 + (1/2000)*mu*w112 + (1/10)*d_throat*length*m_debris
    w213 = (1/10)*a_root*length*m_debris
    w214 = (1/10)*length*m_debris
    w215 = d_throat*m_debris + w214 + (1/200)*mu*w110
    w216 = w111 + (3/400)*mu*w112
    w217 = w111 + (13/2000)*mu*w112
    w218 = w111 + (11/2000)*mu*w112
    w219 = w111 + (9/2000)*mu*w112
    w220 = w111 + (7/2000)*mu*w112
    w221 = w111 + (1/400)*mu*w112
    w222 = w111 + (3/2000)*mu*w112
    w223 = w214 + (19/200)*mu*w110
    w224 = w214 + (17/200)*mu*w110
    w225 = w214 + (3/40)*mu*w110
    w226 = w214 + (13/200)*mu*w110
    w227 = w214 + (11/200)*mu*w110
    w228 = w214 + (9/200)*mu*w110
    w229 = w214 + (7/200)*mu*w110
    w230 = w214 + (1/40)*mu*w110
    w231 = w214 + (3/200)*mu*w110
    w232 = a_root*m_debris + a_root*length*mu + a_root*mu*w114
    w233 = 1/length
    out_kinetic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        (1/2)*(length_dot**2)*(w0 + w3*w6 + w3*w8 + w3*w10 + w3*w12 + w3*w14 + w3*w16 + w3*w18 + w19*w21 + w19*w24 + w19*w27 + w19*w30 + w19*w33 + w19*w36 + w19*w39 + w19*w41 + w19*w44 + w46*w48 + w46*w50 + w51*w53 + w51*w55 + w51*w57 + w51*w59 + w51*w61 + w51*w63 + w51*w65 + w51*w67 + w68*w70 + w68*w72 + w68*w74 + w68*w76 + w68*w78 + w68*w80 + w81*w83 + w81*w85 + w81*w87 + w81*w89 + w81*w91 + w92*w94 + w92*w96 + w92*w98 + w92*w100 + w101*w103 + w101*w105 + w101*w107 + (w1 + (17/1000)*length*mu)*w109 + (19/400)*length*mu) + (1/2)*(phi_10_dot**2)*(J_debris + m_debris*(d_throat**2) + w111 + (1/3000)*mu*w112 + (1/5)*d_throat*length*m_debris) + (1/2)*(phi_1_dot**2)*(w111 + (7/750)*mu*w112) + (1/2)*(phi_2_dot**2)*(w111 + (1/120)*mu*w112) + (1/2)*(phi_3_dot**2)*(w111 + (11/1500)*mu*w112) + (1/2)*(phi_4_dot**2)*(w111 + (19/3000)*mu*w112) + (1/2)*(phi_5_dot**2)*(w111 + (2/375)*mu*w112) + (1/2)*(phi_6_dot**2)*(w111 + (13/3000)*mu*w112) + (1/2)*(phi_7_dot**2)*(w111 + (1/300)*mu*w112) + (1/2)*(phi_8_dot**2)*(w111 + (7/3000)*mu*w112) + (1/2)*(phi_9_dot**2)*(w111 + (1/750)*mu*w112) + (1/2)*(theta_tug_dot**2)*(J_tug + m_debris*w113 + length*mu*w113 + mu*w113*w114) + (1/2)*(x_tug_dot**2)*w115 + (1/2)*(y_tug_dot**2)*w115 + length_dot*phi_10_dot*(w117*w118 - w117*w119 - w117*w120 - w117*w121 - w117*w122 - w117*w123 - w117*w124 - w117*w125 - w117*w126) + length_dot*phi_1_dot*((-(17/2000)*mu*w110 + w127)*w128 + w129*w130 + w131*w132 + w133*w134 + w135*w136 + w137*w138 + w139*w140 + w141*w142 + w143*w118) + length_dot*phi_2_dot*(w129*w144 + w131*w145 + w133*w146 + w135*w147 + w137*w148 + w139*w149 + w141*w150 + (w116 + (17/2000)*mu*w110)*w128 - w143*w119) + length_dot*phi_3_dot*(w129*w151 + w131*w152 + w133*w153 + w135*w154 + w139*w155 + w141*w156 + w157*w138 + w157*w148 - w143*w120) + length_dot*phi_4_dot*(w131*w158 + w133*w159 + w135*w160 + w139*w161 + w141*w162 + w163*w130 + w163*w144 + w163*w151 - w143*w121) + length_dot*phi_5_dot*(w133*w164 + w135*w165 + w139*w166 + w141*w167 + w168*w132 + w168*w145 + w168*w152 + w168*w158 - w143*w122) + length_dot*phi_6_dot*(w135*w169 + w139*w170 + w141*w171 + w172*w134 + w172*w146 + w172*w153 + w172*w159 + w172*w164 - w143*w123) + length_dot*phi_7_dot*(w139*w173 + w141*w174 + w175*w136 + w175*w147 + w175*w154 + w175*w160 + w175*w165 + w175*w169 - w143*w124) + length_dot*phi_8_dot*(w139*w176 + w177*w142 + w177*w150 + w177*w156 + w177*w162 + w177*w167 + w177*w171 + w177*w174 - w143*w125) + length_dot*phi_9_dot*(w178*w140 + w178*w149 + w178*w155 + w178*w161 + w178*w166 + w178*w170 + w178*w173 + w178*w176 - w143*w126) + length_dot*theta_tug_dot*((w179 + (1/40)*a_root*length*mu)*ca.sin(w181) + (w179 + (1/200)*a_root*length*mu)*ca.sin(w182) + (w179 + (3/40)*a_root*length*mu)*ca.sin(w183) + (w179 + (3/200)*a_root*length*mu)*ca.sin(w184) + (w179 + (7/200)*a_root*length*mu)*ca.sin(w185) + (w179 + (9/200)*a_root*length*mu)*ca.sin(w186) + (w179 + (11/200)*a_root*length*mu)*ca.sin(w187) + (w179 + (13/200)*a_root*length*mu)*ca.sin(w188) + (w179 + (17/200)*a_root*length*mu)*ca.sin(w189) + (w179 + (19/200)*a_root*length*mu)*ca.sin(w190)) + length_dot*x_tug_dot*((w0 + (1/40)*length*mu)*w191 + (w0 + w2)*w192 + (w0 + (3/40)*length*mu)*w193 + (w0 + w45)*w194 + (w0 + (7/200)*length*mu)*w195 + (w0 + (9/200)*length*mu)*w196 + (w0 + (11/200)*length*mu)*w197 + (w0 + (13/200)*length*mu)*w198 + (w0 + (17/200)*length*mu)*w199 + (w0 + (19/200)*length*mu)*w200) + length_dot*y_tug_dot*(-(w201 - (19/200)*length*mu)*w202 - (w201 - (17/200)*length*mu)*w203 - (w201 - (13/200)*length*mu)*w204 - (w201 - (11/200)*length*mu)*w205 - (w201 - (9/200)*length*mu)*w206 - (w201 - (7/200)*length*mu)*w207 - (w201 - (3/40)*length*mu)*w208 - (w201 - (3/200)*length*mu)*w209 - (w201 - (1/40)*length*mu)*w210 - (w201 - (1/200)*length*mu)*w211) + phi_10_dot*phi_1_dot*w212*w21 + phi_10_dot*phi_2_dot*w212*w24 + phi_10_dot*phi_3_dot*w212*w27 + phi_10_dot*phi_4_dot*w212*w30 + phi_10_dot*phi_5_dot*w212*w33 + phi_10_dot*phi_6_dot*w212*w36 + phi_10_dot*phi_7_dot*w212*w39 + phi_10_dot*phi_8_dot*w212*w41 + phi_10_dot*phi_9_dot*w212*w44 + phi_10_dot*theta_tug_dot*(a_root*d_throat*m_debris + w213 + (1/200)*a_root*mu*w110)*ca.cos(w182) + phi_10_dot*y_tug_dot*w215*w192 + phi_1_dot*phi_2_dot*(w111 + (17/2000)*mu*w112)*w109 + phi_1_dot*phi_3_dot*w216*w48 + phi_1_dot*phi_4_dot*w217*w103 + phi_1_dot*phi_5_dot*w218*w94 + phi_1_dot*phi_6_dot*w219*w83 + phi_1_dot*phi_7_dot*w220*w70 + phi_1_dot*phi_8_dot*w221*w6 + phi_1_dot*phi_9_dot*w222*w53 + phi_1_dot*theta_tug_dot*(w213 + (19/200)*a_root*mu*w110)*ca.cos(w190) + phi_1_dot*y_tug_dot*w223*w200 + phi_2_dot*phi_3_dot*w216*w50 + phi_2_dot*phi_4_dot*w217*w105 + phi_2_dot*phi_5_dot*w218*w96 + phi_2_dot*phi_6_dot*w219*w85 + phi_2_dot*phi_7_dot*w220*w72 + phi_2_dot*phi_8_dot*w221*w8 + phi_2_dot*phi_9_dot*w222*w55 + phi_2_dot*theta_tug_dot*(w213 + (17/200)*a_root*mu*w110)*ca.cos(w189) + phi_2_dot*y_tug_dot*w224*w199 + phi_3_dot*phi_4_dot*w217*w107 + phi_3_dot*phi_5_dot*w218*w98 + phi_3_dot*phi_6_dot*w219*w87 + phi_3_dot*phi_7_dot*w220*w74 + phi_3_dot*phi_8_dot*w221*w10 + phi_3_dot*phi_9_dot*w222*w57 + phi_3_dot*theta_tug_dot*(w213 + (3/40)*a_root*mu*w110)*ca.cos(w183) + phi_3_dot*y_tug_dot*w225*w193 + phi_4_dot*phi_5_dot*w218*w100 + phi_4_dot*phi_6_dot*w219*w89 + phi_4_dot*phi_7_dot*w220*w76 + phi_4_dot*phi_8_dot*w221*w12 + phi_4_dot*phi_9_dot*w222*w59 + phi_4_dot*theta_tug_dot*(w213 + (13/200)*a_root*mu*w110)*ca.cos(w188) + phi_4_dot*y_tug_dot*w226*w198 + phi_5_dot*phi_6_dot*w219*w91 + phi_5_dot*phi_7_dot*w220*w78 + phi_5_dot*phi_8_dot*w221*w14 + phi_5_dot*phi_9_dot*w222*w61 + phi_5_dot*theta_tug_dot*(w213 + (11/200)*a_root*mu*w110)*ca.cos(w187) + phi_5_dot*y_tug_dot*w227*w197 + phi_6_dot*phi_7_dot*w220*w80 + phi_6_dot*phi_8_dot*w221*w16 + phi_6_dot*phi_9_dot*w222*w63 + phi_6_dot*theta_tug_dot*(w213 + (9/200)*a_root*mu*w110)*ca.cos(w186) + phi_6_dot*y_tug_dot*w228*w196 + phi_7_dot*phi_8_dot*w221*w18 + phi_7_dot*phi_9_dot*w222*w65 + phi_7_dot*theta_tug_dot*(w213 + (7/200)*a_root*mu*w110)*ca.cos(w185) + phi_7_dot*y_tug_dot*w229*w195 + phi_8_dot*phi_9_dot*w222*w67 + phi_8_dot*theta_tug_dot*(w213 + (1/40)*a_root*mu*w110)*ca.cos(w181) + phi_8_dot*y_tug_dot*w230*w191 + phi_9_dot*theta_tug_dot*(w213 + (3/200)*a_root*mu*w110)*ca.cos(w184) + phi_9_dot*y_tug_dot*w231*w194 + theta_tug_dot*y_tug_dot*w232*ca.cos(theta_tug) - phi_10_dot*x_tug_dot*w215*w211 - phi_1_dot*x_tug_dot*w223*w202 - phi_2_dot*x_tug_dot*w224*w203 - phi_3_dot*x_tug_dot*w225*w208 - phi_4_dot*x_tug_dot*w226*w204 - phi_5_dot*x_tug_dot*w227*w205 - phi_6_dot*x_tug_dot*w228*w206 - phi_7_dot*x_tug_dot*w229*w207 - phi_8_dot*x_tug_dot*w230*w210 - phi_9_dot*x_tug_dot*w231*w209 - theta_tug_dot*x_tug_dot*w232*ca.sin(theta_tug),
    ))
    out_elastic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        5*EJ*w233*(w190**2) + 5*EJ*w233*(w43**2) + 5*EJ*w233*((phi_2 - phi_1)**2) + 5*EJ*w233*((phi_3 + w22)**2) + 5*EJ*w233*((phi_4 + w25)**2) + 5*EJ*w233*((phi_5 + w28)**2) + 5*EJ*w233*((phi_6 + w31)**2) + 5*EJ*w233*((phi_7 + w34)**2) + 5*EJ*w233*((phi_8 + w37)**2) + 5*EJ*w233*((phi_9 + w4)**2),
    ))
    out_contact = ca.SX(1, 1)
    return ca.Function("energy", [q, qd, p], [out_kinetic, out_elastic, out_contact], ["q", "qd", "p"], ["kinetic", "elastic", "contact"])


def momentum():
    """
    Linear momentum (px, py) [kg m/s] and angular momentum about
    the origin [kg m^2/s] of the whole system.
    """
    q = ca.SX.sym("q", 14)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, phi_4, phi_5, phi_6, phi_7, phi_8, phi_9, phi_10, length = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 14)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, phi_4_dot, phi_5_dot, phi_6_dot, phi_7_dot, phi_8_dot, phi_9_dot, phi_10_dot, length_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = (1/10)*length_dot*m_debris
    w1 = ca.cos(phi_8)
    w2 = ca.cos(phi_10)
    w3 = ca.cos(phi_3)
    w4 = ca.cos(phi_9)
    w5 = ca.cos(phi_7)
    w6 = ca.cos(phi_6)
    w7 = ca.cos(phi_5)
    w8 = ca.cos(phi_4)
    w9 = ca.cos(phi_2)
    w10 = ca.cos(phi_1)
    w11 = length**2
    w12 = (1/10)*length*m_debris*phi_1_dot + (19/200)*mu*phi_1_dot*w11
    w13 = ca.sin(phi_1)
    w14 = (1/10)*length*m_debris*phi_2_dot + (17/200)*mu*phi_2_dot*w11
    w15 = ca.sin(phi_2)
    w16 = (1/10)*length*m_debris*phi_3_dot + (3/40)*mu*phi_3_dot*w11
    w17 = ca.sin(phi_3)
    w18 = (1/10)*length*m_debris*phi_4_dot + (13/200)*mu*phi_4_dot*w11
    w19 = ca.sin(phi_4)
    w20 = (1/10)*length*m_debris*phi_5_dot + (11/200)*mu*phi_5_dot*w11
    w21 = ca.sin(phi_5)
    w22 = (1/10)*length*m_debris*phi_6_dot + (9/200)*mu*phi_6_dot*w11
    w23 = ca.sin(phi_6)
    w24 = (1/10)*length*m_debris*phi_7_dot + (7/200)*mu*phi_7_dot*w11
    w25 = ca.sin(phi_7)
    w26 = (1/10)*length*m_debris*phi_8_dot + (1/40)*mu*phi_8_dot*w11
    w27 = ca.sin(phi_8)
    w28 = (1/10)*length*m_debris*phi_9_dot + (3/200)*mu*phi_9_dot*w11
    w29 = ca.sin(phi_9)
    w30 = l_probe - length
    w31 = a_root*m_debris*theta_tug_dot + a_root*length*mu*theta_tug_dot + a_root*mu*theta_tug_dot*w30
    w32 = ca.sin(theta_tug)
    w33 = d_throat*m_debris*phi_10_dot + (1/10)*length*m_debris*phi_10_dot + (1/200)*mu*phi_10_dot*w11
    w34 = ca.sin(phi_10)
    w35 = ca.cos(theta_tug)
    w36 = -(1/10)*length_dot*m_debris
    w37 = (1/10)*a_root*length_dot*m_debris
    w38 = -theta_tug
    w39 = phi_8 + w38
    w40 = phi_10 + w38
    w41 = phi_3 + w38
    w42 = phi_9 + w38
    w43 = phi_7 + w38
    w44 = phi_6 + w38
    w45 = phi_5 + w38
    w46 = phi_4 + w38
    w47 = phi_2 + w38
    w48 = phi_1 + w38
    w49 = (1/100)*m_debris*phi_1_dot*w11
    w50 = (1/100)*m_debris*phi_2_dot*w11
    w51 = length**3
    w52 = -phi_2
    w53 = (1/100)*m_debris*phi_3_dot*w11
    w54 = (3/400)*mu*phi_3_dot*w51
    w55 = -phi_3
    w56 = (1/100)*m_debris*phi_4_dot*w11
    w57 = (13/2000)*mu*phi_4_dot*w51
    w58 = -phi_4
    w59 = (1/100)*m_debris*phi_5_dot*w11
    w60 = (11/2000)*mu*phi_5_dot*w51
    w61 = -phi_5
    w62 = (1/100)*m_debris*phi_6_dot*w11
    w63 = (9/2000)*mu*phi_6_dot*w51
    w64 = -phi_6
    w65 = (1/100)*m_debris*phi_7_dot*w11
    w66 = (7/2000)*mu*phi_7_dot*w51
    w67 = -phi_7
    w68 = (1/100)*m_debris*phi_8_dot*w11
    w69 = (1/400)*mu*phi_8_dot*w51
    w70 = -phi_8
    w71 = (1/100)*m_debris*phi_9_dot*w11
    w72 = (3/2000)*mu*phi_9_dot*w51
    w73 = -phi_9
    w74 = (1/10)*a_root*length*m_debris*theta_tug_dot
    w75 = -(1/10)*length_dot*m_debris*y_tug
    w76 = (1/10)*length*m_debris*y_tug_dot
    w77 = (1/100)*m_debris*phi_10_dot*w11
    w78 = (1/2000)*mu*phi_10_dot*w51
    w79 = (1/10)*d_throat*length*m_debris*phi_10_dot
    w80 = phi_1 - phi_10
    w81 = phi_10 + w52
    w82 = phi_10 + w55
    w83 = phi_10 + w58
    w84 = phi_10 + w61
    w85 = phi_10 + w64
    w86 = phi_10 + w67
    w87 = phi_10 + w70
    w88 = phi_10 + w73
    w89 = -(1/10)*length_dot*m_debris*x_tug
    w90 = (1/10)*length*m_debris*x_tug_dot
    w91 = a_root**2
    out_linear = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        m_debris*x_tug_dot + m_tug*x_tug_dot + (w0 + (1/40)*length*length_dot*mu)*w1 + (w0 + (1/200)*length*length_dot*mu)*w2 + (w0 + (3/40)*length*length_dot*mu)*w3 + (w0 + (3/200)*length*length_dot*mu)*w4 + (w0 + (7/200)*length*length_dot*mu)*w5 + (w0 + (9/200)*length*length_dot*mu)*w6 + (w0 + (11/200)*length*length_dot*mu)*w7 + (w0 + (13/200)*length*length_dot*mu)*w8 + (w0 + (17/200)*length*length_dot*mu)*w9 + (w0 + (19/200)*length*length_dot*mu)*w10 - w12*w13 - w14*w15 - w16*w17 - w18*w19 - w20*w21 - w22*w23 - w24*w25 - w26*w27 - w28*w29 - w31*w32 - w33*w34 + length*mu*x_tug_dot + mu*x_tug_dot*w30,
        m_debris*y_tug_dot + m_tug*y_tug_dot + w12*w10 + w14*w9 + w16*w3 + w18*w8 + w20*w7 + w22*w6 + w24*w5 + w26*w1 + w28*w4 + w31*w35 + w33*w2 - (w36 - (19/200)*length*length_dot*mu)*w13 - (w36 - (17/200)*length*length_dot*mu)*w15 - (w36 - (13/200)*length*length_dot*mu)*w19 - (w36 - (11/200)*length*length_dot*mu)*w21 - (w36 - (9/200)*length*length_dot*mu)*w23 - (w36 - (7/200)*length*length_dot*mu)*w25 - (w36 - (3/40)*length*length_dot*mu)*w17 - (w36 - (3/200)*length*length_dot*mu)*w29 - (w36 - (1/40)*length*length_dot*mu)*w27 - (w36 - (1/200)*length*length_dot*mu)*w34 + length*mu*y_tug_dot + mu*y_tug_dot*w30,
    ))
    out_angular = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris*phi_10_dot + J_tug*theta_tug_dot + (w37 + (1/40)*a_root*length*length_dot*mu)*ca.sin(w39) + (w37 + (1/200)*a_root*length*length_dot*mu)*ca.sin(w40) + (w37 + (3/40)*a_root*length*length_dot*mu)*ca.sin(w41) + (w37 + (3/200)*a_root*length*length_dot*mu)*ca.sin(w42) + (w37 + (7/200)*a_root*length*length_dot*mu)*ca.sin(w43) + (w37 + (9/200)*a_root*length*length_dot*mu)*ca.sin(w44) + (w37 + (11/200)*a_root*length*length_dot*mu)*ca.sin(w45) + (w37 + (13/200)*a_root*length*length_dot*mu)*ca.sin(w46) + (w37 + (17/200)*a_root*length*length_dot*mu)*ca.sin(w47) + (w37 + (19/200)*a_root*length*length_dot*mu)*ca.sin(w48) + (w49 + w50 + (17/2000)*mu*phi_1_dot*w51 + (17/2000)*mu*phi_2_dot*w51)*ca.cos(phi_1 + w52) + (w49 + w53 + (3/400)*mu*phi_1_dot*w51 + w54)*ca.cos(phi_1 + w55) + (w49 + w56 + (13/2000)*mu*phi_1_dot*w51 + w57)*ca.cos(phi_1 + w58) + (w49 + w59 + (11/2000)*mu*phi_1_dot*w51 + w60)*ca.cos(phi_1 + w61) + (w49 + w62 + (9/2000)*mu*phi_1_dot*w51 + w63)*ca.cos(phi_1 + w64) + (w49 + w65 + (7/2000)*mu*phi_1_dot*w51 + w66)*ca.cos(phi_1 + w67) + (w49 + w68 + (1/400)*mu*phi_1_dot*w51 + w69)*ca.cos(phi_1 + w70) + (w49 + w71 + (3/2000)*mu*phi_1_dot*w51 + w72)*ca.cos(phi_1 + w73) + (w50 + w53 + (3/400)*mu*phi_2_dot*w51 + w54)*ca.cos(phi_2 + w55) + (w50 + w56 + (13/2000)*mu*phi_2_dot*w51 + w57)*ca.cos(phi_2 + w58) + (w50 + w59 + (11/2000)*mu*phi_2_dot*w51 + w60)*ca.cos(phi_2 + w61) + (w50 + w62 + (9/2000)*mu*phi_2_dot*w51 + w63)*ca.cos(phi_2 + w64) + (w50 + w65 + (7/2000)*mu*phi_2_dot*w51 + w66)*ca.cos(phi_2 + w67) + (w50 + w68 + (1/400)*mu*phi_2_dot*w51 + w69)*ca.cos(phi_2 + w70) + (w50 + w71 + (3/2000)*mu*phi_2_dot*w51 + w72)*ca.cos(phi_2 + w73) + (w53 + w56 + (13/2000)*mu*phi_3_dot*w51 + w57)*ca.cos(phi_3 + w58) + (w53 + w59 + (11/2000)*mu*phi_3_dot*w51 + w60)*ca.cos(phi_3 + w61) + (w53 + w62 + (9/2000)*mu*phi_3_dot*w51 + w63)*ca.cos(phi_3 + w64) + (w53 + w65 + (7/2000)*mu*phi_3_dot*w51 + w66)*ca.cos(phi_3 + w67) + (w53 + w68 + (1/400)*mu*phi_3_dot*w51 + w69)*ca.cos(phi_3 + w70) + (w53 + w71 + (3/2000)*mu*phi_3_dot*w51 + w72)*ca.cos(phi_3 + w73) + (w56 + w59 + (11/2000)*mu*phi_4_dot*w51 + w60)*ca.cos(phi_4 + w61) + (w56 + w62 + (9/2000)*mu*phi_4_dot*w51 + w63)*ca.cos(phi_4 + w64) + (w56 + w65 + (7/2000)*mu*phi_4_dot*w51 + w66)*ca.cos(phi_4 + w67) + (w56 + w68 + (1/400)*mu*phi_4_dot*w51 + w69)*ca.cos(phi_4 + w70) + (w56 + w71 + (3/2000)*mu*phi_4_dot*w51 + w72)*ca.cos(phi_4 + w73) + (w59 + w62 + (9/2000)*mu*phi_5_dot*w51 + w63)*ca.cos(phi_5 + w64) + (w59 + w65 + (7/2000)*mu*phi_5_dot*w51 + w66)*ca.cos(phi_5 + w67) + (w59 + w68 + (1/400)*mu*phi_5_dot*w51 + w69)*ca.cos(phi_5 + w70) + (w59 + w71 + (3/2000)*mu*phi_5_dot*w51 + w72)*ca.cos(phi_5 + w73) + (w62 + w65 + (7/2000)*mu*phi_6_dot*w51 + w66)*ca.cos(phi_6 + w67) + (w62 + w68 + (1/400)*mu*phi_6_dot*w51 + w69)*ca.cos(phi_6 + w70) + (w62 + w71 + (3/2000)*mu*phi_6_dot*w51 + w72)*ca.cos(phi_6 + w73) + (w65 + w68 + (1/400)*mu*phi_7_dot*w51 + w69)*ca.cos(phi_7 + w70) + (w65 + w71 + (3/2000)*mu*phi_7_dot*w51 + w72)*ca.cos(phi_7 + w73) + (w68 + w71 + (3/2000)*mu*phi_8_dot*w51 + w72)*ca.cos(phi_8 + w73) + ((1/10)*a_root*length*m_debris*phi_1_dot + w74 + (19/200)*a_root*mu*phi_1_dot*w11 + (19/200)*a_root*mu*theta_tug_dot*w11)*ca.cos(w48) + ((1/10)*a_root*length*m_debris*phi_2_dot + w74 + (17/200)*a_root*mu*phi_2_dot*w11 + (17/200)*a_root*mu*theta_tug_dot*w11)*ca.cos(w47) + ((1/10)*a_root*length*m_debris*phi_3_dot + w74 + (3/40)*a_root*mu*phi_3_dot*w11 + (3/40)*a_root*mu*theta_tug_dot*w11)*ca.cos(w41) + ((1/10)*a_root*length*m_debris*phi_4_dot + w74 + (13/200)*a_root*mu*phi_4_dot*w11 + (13/200)*a_root*mu*theta_tug_dot*w11)*ca.cos(w46) + ((1/10)*a_root*length*m_debris*phi_5_dot + w74 + (11/200)*a_root*mu*phi_5_dot*w11 + (11/200)*a_root*mu*theta_tug_dot*w11)*ca.cos(w45) + ((1/10)*a_root*length*m_debris*phi_6_dot + w74 + (9/200)*a_root*mu*phi_6_dot*w11 + (9/200)*a_root*mu*theta_tug_dot*w11)*ca.cos(w44) + ((1/10)*a_root*length*m_debris*phi_7_dot + w74 + (7/200)*a_root*mu*phi_7_dot*w11 + (7/200)*a_root*mu*theta_tug_dot*w11)*ca.cos(w43) + ((1/10)*a_root*length*m_debris*phi_8_dot + w74 + (1/40)*a_root*mu*phi_8_dot*w11 + (1/40)*a_root*mu*theta_tug_dot*w11)*ca.cos(w39) + ((1/10)*a_root*length*m_debris*phi_9_dot + w74 + (3/200)*a_root*mu*phi_9_dot*w11 + (3/200)*a_root*mu*theta_tug_dot*w11)*ca.cos(w42) + (a_root*m_debris*y_tug_dot + a_root*length*mu*y_tug_dot + a_root*m_debris*theta_tug_dot*x_tug + a_root*mu*y_tug_dot*w30 + a_root*length*mu*theta_tug_dot*x_tug + a_root*mu*theta_tug_dot*x_tug*w30)*w35 + (w75 + w76 + (1/40)*mu*y_tug_dot*w11 - (1/40)*length*length_dot*mu*y_tug + (1/10)*length*m_debris*phi_8_dot*x_tug + (1/40)*mu*phi_8_dot*x_tug*w11)*w1 + (w75 + w76 + (3/40)*mu*y_tug_dot*w11 - (3/40)*length*length_dot*mu*y_tug + (1/10)*length*m_debris*phi_3_dot*x_tug + (3/40)*mu*phi_3_dot*x_tug*w11)*w3 + (w75 + w76 + (3/200)*mu*y_tug_dot*w11 - (3/200)*length*length_dot*mu*y_tug + (1/10)*length*m_debris*phi_9_dot*x_tug + (3/200)*mu*phi_9_dot*x_tug*w11)*w4 + (w75 + w76 + (7/200)*mu*y_tug_dot*w11 - (7/200)*length*length_dot*mu*y_tug + (1/10)*length*m_debris*phi_7_dot*x_tug + (7/200)*mu*phi_7_dot*x_tug*w11)*w5 + (w75 + w76 + (9/200)*mu*y_tug_dot*w11 - (9/200)*length*length_dot*mu*y_tug + (1/10)*length*m_debris*phi_6_dot*x_tug + (9/200)*mu*phi_6_dot*x_tug*w11)*w6 + (w75 + w76 + (11/200)*mu*y_tug_dot*w11 - (11/200)*length*length_dot*mu*y_tug + (1/10)*length*m_debris*phi_5_dot*x_tug + (11/200)*mu*phi_5_dot*x_tug*w11)*w7 + (w75 + w76 + (13/200)*mu*y_tug_dot*w11 - (13/200)*length*length_dot*mu*y_tug + (1/10)*length*m_debris*phi_4_dot*x_tug + (13/200)*mu*phi_4_dot*x_tug*w11)*w8 + (w75 + w76 + (17/200)*mu*y_tug_dot*w11 - (17/200)*length*length_dot*mu*y_tug + (1/10)*length*m_debris*phi_2_dot*x_tug + (17/200)*mu*phi_2_dot*x_tug*w11)*w9 + (w75 + w76 + (19/200)*mu*y_tug_dot*w11 - (19/200)*length*length_dot*mu*y_tug + (1/10)*length*m_debris*phi_1_dot*x_tug + (19/200)*mu*phi_1_dot*x_tug*w11)*w10 + (w77 + w49 + w78 + (1/2000)*mu*phi_1_dot*w51 + w79 + (1/10)*d_throat*length*m_debris*phi_1_dot)*ca.cos(w80) + (w77 + w50 + w78 + (1/2000)*mu*phi_2_dot*w51 + w79 + (1/10)*d_throat*length*m_debris*phi_2_dot)*ca.cos(w81) + (w77 + w53 + w78 + (1/2000)*mu*phi_3_dot*w51 + w79 + (1/10)*d_throat*length*m_debris*phi_3_dot)*ca.cos(w82) + (w77 + w56 + w78 + (1/2000)*mu*phi_4_dot*w51 + w79 + (1/10)*d_throat*length*m_debris*phi_4_dot)*ca.cos(w83) + (w77 + w59 + w78 + (1/2000)*mu*phi_5_dot*w51 + w79 + (1/10)*d_throat*length*m_debris*phi_5_dot)*ca.cos(w84) + (w77 + w62 + w78 + (1/2000)*mu*phi_6_dot*w51 + w79 + (1/10)*d_throat*length*m_debris*phi_6_dot)*ca.cos(w85) + (w77 + w65 + w78 + (1/2000)*mu*phi_7_dot*w51 + w79 + (1/10)*d_throat*length*m_debris*phi_7_dot)*ca.cos(w86) + (w77 + w68 + w78 + (1/2000)*mu*phi_8_dot*w51 + w79 + (1/10)*d_throat*length*m_debris*phi_8_dot)*ca.cos(w87) + (w77 + w71 + w78 + (1/2000)*mu*phi_9_dot*w51 + w79 + (1/10)*d_throat*length*m_debris*phi_9_dot)*ca.cos(w88) + (a_root*d_throat*m_debris*phi_10_dot + a_root*d_throat*m_debris*theta_tug_dot + (1/10)*a_root*length*m_debris*phi_10_dot + w74 + (1/200)*a_root*mu*phi_10_dot*w11 + (1/200)*a_root*mu*theta_tug_dot*w11)*ca.cos(w40) + (d_throat*m_debris*y_tug_dot + w75 + w76 + (1/200)*mu*y_tug_dot*w11 + d_throat*m_debris*phi_10_dot*x_tug - (1/200)*length*length_dot*mu*y_tug + (1/10)*length*m_debris*phi_10_dot*x_tug + (1/200)*mu*phi_10_dot*x_tug*w11)*w2 - (a_root*m_debris*x_tug_dot + a_root*length*mu*x_tug_dot + a_root*mu*x_tug_dot*w30 - a_root*m_debris*theta_tug_dot*y_tug - a_root*length*mu*theta_tug_dot*y_tug - a_root*mu*theta_tug_dot*y_tug*w30)*w32 - (w89 + w90 + (1/40)*mu*x_tug_dot*w11 - (1/10)*length*m_debris*phi_8_dot*y_tug - (1/40)*length*length_dot*mu*x_tug - (1/40)*mu*phi_8_dot*y_tug*w11)*w27 - (w89 + w90 + (3/40)*mu*x_tug_dot*w11 - (3/40)*length*length_dot*mu*x_tug - (3/40)*mu*phi_3_dot*y_tug*w11 - (1/10)*length*m_debris*phi_3_dot*y_tug)*w17 - (w89 + w90 + (3/200)*mu*x_tug_dot*w11 - (3/200)*length*length_dot*mu*x_tug - (3/200)*mu*phi_9_dot*y_tug*w11 - (1/10)*length*m_debris*phi_9_dot*y_tug)*w29 - (w89 + w90 + (7/200)*mu*x_tug_dot*w11 - (7/200)*length*length_dot*mu*x_tug - (7/200)*mu*phi_7_dot*y_tug*w11 - (1/10)*length*m_debris*phi_7_dot*y_tug)*w25 - (w89 + w90 + (9/200)*mu*x_tug_dot*w11 - (9/200)*length*length_dot*mu*x_tug - (9/200)*mu*phi_6_dot*y_tug*w11 - (1/10)*length*m_debris*phi_6_dot*y_tug)*w23 - (w89 + w90 + (11/200)*mu*x_tug_dot*w11 - (11/200)*length*length_dot*mu*x_tug - (11/200)*mu*phi_5_dot*y_tug*w11 - (1/10)*length*m_debris*phi_5_dot*y_tug)*w21 - (w89 + w90 + (13/200)*mu*x_tug_dot*w11 - (13/200)*length*length_dot*mu*x_tug - (13/200)*mu*phi_4_dot*y_tug*w11 - (1/10)*length*m_debris*phi_4_dot*y_tug)*w19 - (w89 + w90 + (17/200)*mu*x_tug_dot*w11 - (17/200)*length*length_dot*mu*x_tug - (17/200)*mu*phi_2_dot*y_tug*w11 - (1/10)*length*m_debris*phi_2_dot*y_tug)*w15 - (w89 + w90 + (19/200)*mu*x_tug_dot*w11 - (19/200)*length*length_dot*mu*x_tug - (19/200)*mu*phi_1_dot*y_tug*w11 - (1/10)*length*m_debris*phi_1_dot*y_tug)*w13 - (d_throat*m_debris*x_tug_dot + w89 + w90 + (1/200)*mu*x_tug_dot*w11 - d_throat*m_debris*phi_10_dot*y_tug - (1/10)*length*m_debris*phi_10_dot*y_tug - (1/200)*length*length_dot*mu*x_tug - (1/200)*mu*phi_10_dot*y_tug*w11)*w34 + m_debris*phi_10_dot*(d_throat**2) + m_debris*theta_tug_dot*w91 + m_debris*x_tug*y_tug_dot + m_tug*x_tug*y_tug_dot - m_debris*x_tug_dot*y_tug - m_tug*x_tug_dot*y_tug + w77 + w49 + w50 + w53 + w56 + w59 + w62 + w65 + w68 + w71 + (1/120)*mu*phi_2_dot*w51 + (1/300)*mu*phi_7_dot*w51 + (1/750)*mu*phi_9_dot*w51 + (1/3000)*mu*phi_10_dot*w51 + (2/375)*mu*phi_5_dot*w51 + (7/750)*mu*phi_1_dot*w51 + (7/3000)*mu*phi_8_dot*w51 + (11/1500)*mu*phi_3_dot*w51 + (13/3000)*mu*phi_6_dot*w51 + (19/3000)*mu*phi_4_dot*w51 + length*mu*theta_tug_dot*w91 + length*mu*x_tug*y_tug_dot + mu*theta_tug_dot*w91*w30 + mu*x_tug*y_tug_dot*w30 - length*mu*x_tug_dot*y_tug - mu*x_tug_dot*y_tug*w30 - (1/10)*d_throat*length_dot*m_debris*ca.sin(w81) - (1/10)*d_throat*length_dot*m_debris*ca.sin(w82) - (1/10)*d_throat*length_dot*m_debris*ca.sin(w83) - (1/10)*d_throat*length_dot*m_debris*ca.sin(w84) - (1/10)*d_throat*length_dot*m_debris*ca.sin(w85) - (1/10)*d_throat*length_dot*m_debris*ca.sin(w86) - (1/10)*d_throat*length_dot*m_debris*ca.sin(w87) - (1/10)*d_throat*length_dot*m_debris*ca.sin(w88) + (1/5)*d_throat*length*m_debris*phi_10_dot + (1/10)*d_throat*length_dot*m_debris*ca.sin(w80),
    ))
    return ca.Function("momentum", [q, qd, p], [out_linear, out_angular], ["q", "qd", "p"], ["linear", "angular"])


def mass_properties():
    """
    Total mass [kg], centre of mass (x, y) [m] and polar moment
    of inertia about the origin [kg m^2].
    """
    q = ca.SX.sym("q", 14)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, phi_4, phi_5, phi_6, phi_7, phi_8, phi_9, phi_10, length = ca.vertsplit(q)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = l_probe - length
    w1 = m_debris + m_tug + length*mu + mu*w0
    w2 = 1/w1
    w3 = (1/10)*length*m_debris
    w4 = length**2
    w5 = ca.cos(phi_8)
    w6 = ca.cos(phi_3)
    w7 = ca.cos(phi_9)
    w8 = ca.cos(phi_7)
    w9 = ca.cos(phi_6)
    w10 = ca.cos(phi_5)
    w11 = ca.cos(phi_4)
    w12 = ca.cos(phi_2)
    w13 = ca.cos(phi_1)
    w14 = ca.cos(theta_tug)
    w15 = ca.cos(phi_10)
    w16 = -(1/10)*length*m_debris
    w17 = ca.sin(phi_1)
    w18 = ca.sin(phi_2)
    w19 = ca.sin(phi_4)
    w20 = ca.sin(phi_5)
    w21 = ca.sin(phi_6)
    w22 = ca.sin(phi_7)
    w23 = ca.sin(phi_3)
    w24 = ca.sin(phi_9)
    w25 = ca.sin(phi_8)
    w26 = ca.sin(theta_tug)
    w27 = ca.sin(phi_10)
    w28 = a_root**2
    w29 = x_tug**2
    w30 = y_tug**2
    w31 = (1/50)*m_debris*w4
    w32 = length**3
    w33 = w31 + (1/200)*mu*w32
    w34 = -phi_8
    w35 = w31 + (3/200)*mu*w32
    w36 = -phi_3
    w37 = w31 + (3/1000)*mu*w32
    w38 = -phi_9
    w39 = w31 + (7/1000)*mu*w32
    w40 = -phi_7
    w41 = w31 + (9/1000)*mu*w32
    w42 = -phi_6
    w43 = w31 + (11/1000)*mu*w32
    w44 = -phi_5
    w45 = w31 + (13/1000)*mu*w32
    w46 = -phi_4
    w47 = -phi_2
    w48 = (1/5)*a_root*length*m_debris
    w49 = -theta_tug
    w50 = (1/5)*length*m_debris*x_tug
    w51 = (1/5)*d_throat*length*m_debris
    w52 = w31 + (1/1000)*mu*w32 + w51
    w53 = -(1/5)*length*m_debris*y_tug
    out_mass = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        w1,
    ))
    out_centre = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w2*(m_debris*x_tug + m_tug*x_tug + (w3 + (1/40)*mu*w4)*w5 + (w3 + (3/40)*mu*w4)*w6 + (w3 + (3/200)*mu*w4)*w7 + (w3 + (7/200)*mu*w4)*w8 + (w3 + (9/200)*mu*w4)*w9 + (w3 + (11/200)*mu*w4)*w10 + (w3 + (13/200)*mu*w4)*w11 + (w3 + (17/200)*mu*w4)*w12 + (w3 + (19/200)*mu*w4)*w13 + (a_root*m_debris + a_root*length*mu + a_root*mu*w0)*w14 + (d_throat*m_debris + w3 + (1/200)*mu*w4)*w15 + length*mu*x_tug + mu*x_tug*w0),
        w2*(m_debris*y_tug + m_tug*y_tug - (-(19/200)*mu*w4 + w16)*w17 - (-(17/200)*mu*w4 + w16)*w18 - (-(13/200)*mu*w4 + w16)*w19 - (-(11/200)*mu*w4 + w16)*w20 - (-(9/200)*mu*w4 + w16)*w21 - (-(7/200)*mu*w4 + w16)*w22 - (-(3/40)*mu*w4 + w16)*w23 - (-(3/200)*mu*w4 + w16)*w24 - (w16 - (1/40)*mu*w4)*w25 - (-a_root*m_debris - a_root*length*mu - a_root*mu*w0)*w26 - (-d_throat*m_debris + w16 - (1/200)*mu*w4)*w27 + length*mu*y_tug + mu*y_tug*w0),
    ))
    out_polar_inertia = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris + J_tug + m_debris*w28 + m_debris*(d_throat**2) + m_debris*w29 + m_debris*w30 + m_tug*w29 + m_tug*w30 + w33*ca.cos(phi_1 + w34) + w33*ca.cos(phi_2 + w34) + w33*ca.cos(phi_3 + w34) + w33*ca.cos(phi_4 + w34) + w33*ca.cos(phi_5 + w34) + w33*ca.cos(phi_6 + w34) + w33*ca.cos(phi_7 + w34) + w35*ca.cos(phi_1 + w36) + w35*ca.cos(phi_2 + w36) + w37*ca.cos(phi_1 + w38) + w37*ca.cos(phi_2 + w38) + w37*ca.cos(phi_3 + w38) + w37*ca.cos(phi_4 + w38) + w37*ca.cos(phi_5 + w38) + w37*ca.cos(phi_6 + w38) + w37*ca.cos(phi_7 + w38) + w37*ca.cos(phi_8 + w38) + w39*ca.cos(phi_1 + w40) + w39*ca.cos(phi_2 + w40) + w39*ca.cos(phi_3 + w40) + w39*ca.cos(phi_4 + w40) + w39*ca.cos(phi_5 + w40) + w39*ca.cos(phi_6 + w40) + w41*ca.cos(phi_1 + w42) + w41*ca.cos(phi_2 + w42) + w41*ca.cos(phi_3 + w42) + w41*ca.cos(phi_4 + w42) + w41*ca.cos(phi_5 + w42) + w43*ca.cos(phi_1 + w44) + w43*ca.cos(phi_2 + w44) + w43*ca.cos(phi_3 + w44) + w43*ca.cos(phi_4 + w44) + w45*ca.cos(phi_1 + w46) + w45*ca.cos(phi_2 + w46) + w45*ca.cos(phi_3 + w46) + (w31 + (17/1000)*mu*w32)*ca.cos(phi_1 + w47) + (w48 + (1/20)*a_root*mu*w4)*ca.cos(phi_8 + w49) + (w48 + (3/20)*a_root*mu*w4)*ca.cos(phi_3 + w49) + (w48 + (3/100)*a_root*mu*w4)*ca.cos(phi_9 + w49) + (w48 + (7/100)*a_root*mu*w4)*ca.cos(phi_7 + w49) + (w48 + (9/100)*a_root*mu*w4)*ca.cos(phi_6 + w49) + (w48 + (11/100)*a_root*mu*w4)*ca.cos(phi_5 + w49) + (w48 + (13/100)*a_root*mu*w4)*ca.cos(phi_4 + w49) + (w48 + (17/100)*a_root*mu*w4)*ca.cos(phi_2 + w49) + (w48 + (19/100)*a_root*mu*w4)*ca.cos(phi_1 + w49) + (w50 + (1/20)*mu*x_tug*w4)*w5 + (w50 + (3/20)*mu*x_tug*w4)*w6 + (w50 + (3/100)*mu*x_tug*w4)*w7 + (w50 + (7/100)*mu*x_tug*w4)*w8 + (w50 + (9/100)*mu*x_tug*w4)*w9 + (w50 + (11/100)*mu*x_tug*w4)*w10 + (w50 + (13/100)*mu*x_tug*w4)*w11 + (w50 + (17/100)*mu*x_tug*w4)*w12 + (w50 + (19/100)*mu*x_tug*w4)*w13 + w52*ca.cos(phi_1 - phi_10) + w52*ca.cos(phi_10 + w47) + w52*ca.cos(phi_10 + w36) + w52*ca.cos(phi_10 + w46) + w52*ca.cos(phi_10 + w44) + w52*ca.cos(phi_10 + w42) + w52*ca.cos(phi_10 + w40) + w52*ca.cos(phi_10 + w34) + w52*ca.cos(phi_10 + w38) + (2*a_root*d_throat*m_debris + w48 + (1/100)*a_root*mu*w4)*ca.cos(phi_10 + w49) + (2*a_root*m_debris*x_tug + 2*a_root*length*mu*x_tug + 2*a_root*mu*x_tug*w0)*w14 + (2*d_throat*m_debris*x_tug + w50 + (1/100)*mu*x_tug*w4)*w15 - (-(19/100)*mu*y_tug*w4 + w53)*w17 - (-(17/100)*mu*y_tug*w4 + w53)*w18 - (-(13/100)*mu*y_tug*w4 + w53)*w19 - (-(11/100)*mu*y_tug*w4 + w53)*w20 - (-(9/100)*mu*y_tug*w4 + w53)*w21 - (-(7/100)*mu*y_tug*w4 + w53)*w22 - (-(3/20)*mu*y_tug*w4 + w53)*w23 - (-(3/100)*mu*y_tug*w4 + w53)*w24 - (w53 - (1/20)*mu*y_tug*w4)*w25 - (-2*a_root*m_debris*y_tug - 2*a_root*length*mu*y_tug - 2*a_root*mu*y_tug*w0)*w26 - (-2*d_throat*m_debris*y_tug + w53 - (1/100)*mu*y_tug*w4)*w27 + (1/10)*m_debris*w4 + (29/600)*mu*w32 + length*mu*w28 + length*mu*w29 + length*mu*w30 + mu*w28*w0 + mu*w29*w0 + mu*w30*w0 + w51,
    ))
    return ca.Function("mass_properties", [q, p], [out_mass, out_centre, out_polar_inertia], ["q", "p"], ["mass", "centre", "polar_inertia"])


def tip():
    """
    Probe tip in the debris frame: axial s and lateral zeta [m] and their
    rates [m/s] (velocity relative to the debris).
    """
    q = ca.SX.sym("q", 14)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, phi_4, phi_5, phi_6, phi_7, phi_8, phi_9, phi_10, length = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 14)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, phi_4_dot, phi_5_dot, phi_6_dot, phi_7_dot, phi_8_dot, phi_9_dot, phi_10_dot, length_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    out_position = ca.SX(ca.Sparsity.triplet(2, 1, [0], [0]), ca.vertcat(
        d_throat,
    ))
    out_velocity = ca.SX(2, 1)
    return ca.Function("tip", [q, qd, p], [out_position, out_velocity], ["q", "qd", "p"], ["position", "velocity"])


def joint_moments():
    """
    Moment of each joint's spring and damper on its outer link
    [N m]; joint 1 is the root (tug to link 1).
    """
    q = ca.SX.sym("q", 14)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, phi_4, phi_5, phi_6, phi_7, phi_8, phi_9, phi_10, length = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 14)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, phi_4_dot, phi_5_dot, phi_6_dot, phi_7_dot, phi_8_dot, phi_9_dot, phi_10_dot, length_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = 1/length
    out_moments = ca.SX(ca.Sparsity.triplet(10, 1, [0, 1, 2, 3, 4, 5, 6, 7, 8, 9], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]), ca.vertcat(
        -10*D_bend*w0*(phi_1_dot - theta_tug_dot) - 10*EJ*w0*(phi_1 - theta_tug),
        -10*D_bend*w0*(phi_2_dot - phi_1_dot) - 10*EJ*w0*(phi_2 - phi_1),
        -10*D_bend*w0*(phi_3_dot - phi_2_dot) - 10*EJ*w0*(phi_3 - phi_2),
        -10*D_bend*w0*(phi_4_dot - phi_3_dot) - 10*EJ*w0*(phi_4 - phi_3),
        -10*D_bend*w0*(phi_5_dot - phi_4_dot) - 10*EJ*w0*(phi_5 - phi_4),
        -10*D_bend*w0*(phi_6_dot - phi_5_dot) - 10*EJ*w0*(phi_6 - phi_5),
        -10*D_bend*w0*(phi_7_dot - phi_6_dot) - 10*EJ*w0*(phi_7 - phi_6),
        -10*D_bend*w0*(phi_8_dot - phi_7_dot) - 10*EJ*w0*(phi_8 - phi_7),
        -10*D_bend*w0*(phi_9_dot - phi_8_dot) - 10*EJ*w0*(phi_9 - phi_8),
        -10*D_bend*w0*(phi_10_dot - phi_9_dot) - 10*EJ*w0*(phi_10 - phi_9),
    ))
    return ca.Function("joint_moments", [q, qd, p], [out_moments], ["q", "qd", "p"], ["moments"])


def mid_point():
    """
    Position [m] and velocity [m/s] of the probe's middle.
    """
    q = ca.SX.sym("q", 14)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, phi_4, phi_5, phi_6, phi_7, phi_8, phi_9, phi_10, length = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 14)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, phi_4_dot, phi_5_dot, phi_6_dot, phi_7_dot, phi_8_dot, phi_9_dot, phi_10_dot, length_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = ca.cos(theta_tug)
    w1 = ca.cos(phi_1)
    w2 = ca.cos(phi_2)
    w3 = ca.cos(phi_3)
    w4 = ca.cos(phi_4)
    w5 = ca.cos(phi_5)
    w6 = ca.sin(theta_tug)
    w7 = ca.sin(phi_1)
    w8 = ca.sin(phi_2)
    w9 = ca.sin(phi_3)
    w10 = ca.sin(phi_4)
    w11 = ca.sin(phi_5)
    out_position = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        x_tug + a_root*w0 + (1/10)*length*w1 + (1/10)*length*w2 + (1/10)*length*w3 + (1/10)*length*w4 + (1/10)*length*w5,
        y_tug + a_root*w6 + (1/10)*length*w7 + (1/10)*length*w8 + (1/10)*length*w9 + (1/10)*length*w10 + (1/10)*length*w11,
    ))
    out_velocity = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        x_tug_dot + (1/10)*length_dot*w1 + (1/10)*length_dot*w2 + (1/10)*length_dot*w3 + (1/10)*length_dot*w4 + (1/10)*length_dot*w5 - a_root*theta_tug_dot*w6 - (1/10)*length*phi_1_dot*w7 - (1/10)*length*phi_2_dot*w8 - (1/10)*length*phi_3_dot*w9 - (1/10)*length*phi_4_dot*w10 - (1/10)*length*phi_5_dot*w11,
        y_tug_dot + (1/10)*length_dot*w7 + (1/10)*length_dot*w8 + (1/10)*length_dot*w9 + (1/10)*length_dot*w10 + (1/10)*length_dot*w11 + a_root*theta_tug_dot*w0 + (1/10)*length*phi_1_dot*w1 + (1/10)*length*phi_2_dot*w2 + (1/10)*length*phi_3_dot*w3 + (1/10)*length*phi_4_dot*w4 + (1/10)*length*phi_5_dot*w5,
    ))
    return ca.Function("mid_point", [q, qd, p], [out_position, out_velocity], ["q", "qd", "p"], ["position", "velocity"])
