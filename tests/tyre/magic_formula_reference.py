#!/usr/bin/python3
"""Independent transcription of Sharp, Evangelou & Limebeer 2004 eqs. (1)-(31)
with the choices of MODEL.md §7, for the 180/55 rear tyre; prints the values
asserted in magic_formula_full_reference_test.cpp. Written from the seed's
text, not from src/tyre. Run: /usr/bin/python3 tests/tyre/magic_formula_reference.py
"""
from math import *
# 180/55 rear: Table I with §4.5 pDx1/pDx2; Table II/III bottom rows; §4.4; Fz0 1600; R0 0.09
L=dict(Cx=1.6064,pDx1=1.355,pDx2=-0.0603,pEx1=0.0263,pEx2=0.27056,pEx3=-0.0769,pEx4=1.1268,pKx1=25.94,pKx2=-4.233,pKx3=0.3369)
Y=dict(Cy=0.9,pDy1=1.3,pDy2=0,pDy3=0,pEy1=-2.2227,pEy2=-1.669,pEy4=-4.288,pKy1=15.791,pKy2=1.6935,pKy3=1.4604,pKy4=0.669,pKy5=0.18708,Cg=0.61397,pKy6=0.45512,pKy7=0.013293,Eg=-19.99)
Z=dict(Ct=1.3153,qBz1=10.041,qBz2=-1.61e-8,qBz5=-0.76784,qBz6=0.73422,qBz9=16.39,qBz10=-0.35549,qDz1=0.26331,qDz2=0.030987,qDz3=-0.62013,qDz4=0.98524,qDz8=0.50453,qDz9=0.36312,qDz10=-0.19168,qDz11=-0.40709,qEz1=-0.19924,qEz2=-0.017638,qEz5=3.6511,qHz3=-0.028448,qHz4=-0.009862)
C=dict(rBx1=13.476,rBx2=11.354,Cxa=1.1231,rBy1=7.7856,rBy2=8.1697,rBy3=-0.05914,Cyk=1.0533)
Fz0=1600.0; R0=0.09
sg=lambda x: -1.0 if x<0 else 1.0
def mf(b,g,Fz,k):
    dfz=(Fz-Fz0)/Fz0
    # (2)-(6)
    Dx=(L['pDx1']+L['pDx2']*dfz)*Fz
    Ex=(L['pEx1']+L['pEx2']*dfz+L['pEx3']*dfz**2)*(1-L['pEx4']*sg(k))
    Kxk=Fz*(L['pKx1']+L['pKx2']*dfz)*exp(L['pKx3']*dfz)
    Bx=Kxk/(L['Cx']*Dx)
    Fx0=Dx*sin(L['Cx']*atan(Bx*k-Ex*(Bx*k-atan(Bx*k))))
    def lat(g):
        Dy=Fz*Y['pDy1']*exp(Y['pDy2']*dfz)/(1+Y['pDy3']*g*g)
        Ey=Y['pEy1']+Y['pEy2']*g*g+Y['pEy4']*g*sg(b)
        Kya=Y['pKy1']*Fz0*sin(Y['pKy2']*atan(Fz/((Y['pKy3']+Y['pKy4']*g*g)*Fz0)))/(1+Y['pKy5']*g*g)
        By=Kya/(Y['Cy']*Dy)
        Kyg=(Y['pKy6']+Y['pKy7']*dfz)*Fz
        Bg=Kyg/(Y['Cg']*Dy)
        F=Dy*sin(Y['Cy']*atan(By*b-Ey*(By*b-atan(By*b)))+Y['Cg']*atan(Bg*g-Y['Eg']*(Bg*g-atan(Bg*g))))
        return F,Kya,By
    Fy0,Kya,By=lat(g)
    Fy00,Kya0,_=lat(0.0)
    # (23)-(26)
    Bxa=C['rBx1']*cos(atan(C['rBx2']*k))
    Fx=cos(C['Cxa']*atan(Bxa*b))*Fx0
    Byk=C['rBy1']*cos(atan(C['rBy2']*(b-C['rBy3'])))
    Gy=cos(C['Cyk']*atan(Byk*k))
    Fy=Gy*Fy0; Fyg0=Gy*Fy00
    # (17)-(22)
    Bt=(Z['qBz1']+Z['qBz2']*dfz)*(1+Z['qBz5']*abs(g)+Z['qBz6']*g*g)
    Dt=Fz*(R0/Fz0)*(Z['qDz1']+Z['qDz2']*dfz)*(1+Z['qDz3']*abs(g)+Z['qDz4']*g*g)
    Et=(Z['qEz1']+Z['qEz2']*dfz)*(1+Z['qEz5']*g*(2/pi)*atan(Bt*Z['Ct']*b))
    SHr=(Z['qHz3']+Z['qHz4']*dfz)*g
    Br=Z['qBz9']+Z['qBz10']*By*Y['Cy']
    Dr=Fz*R0*((Z['qDz8']+Z['qDz9']*dfz)*g+(Z['qDz10']+Z['qDz11']*dfz)*g*abs(g))/sqrt(1+b*b)
    # (27)-(31)
    kk=Kxk*k/Kya0
    lt=sqrt(b*b+kk*kk)*sg(b)
    lr=sqrt((b+SHr)**2+kk*kk)*sg(b+SHr)
    Mzt=-Dt*cos(Z['Ct']*atan(Bt*lt-Et*(Bt*lt-atan(Bt*lt))))/sqrt(1+b*b)*Fyg0
    Mzr=Dr*cos(atan(Br*lr))
    return dict(Fx0=Fx0,Fy0=Fy0,lam_t=lt,lam_r=lr,Mzt=Mzt,Mzr=Mzr,Fx=Fx,Fy=Fy,Mz=Mzt+Mzr)
for args in [(radians(3),radians(25),2000.0,0.05),(radians(-2),radians(-40),1200.0,-0.08),(radians(1),radians(30),1600.0,0.0)]:
    print(args)
    for name, value in mf(*args).items():
        print(f"   {name} = {value:.15g}")
