# A user's rock as another tool would write it: an icosphere cut by fracture planes, with two
# grooves and a wavy surface; positions and faces only (no UVs, no normals, no maps). Deterministic.
#   python3 docs/examples/user_rock.py OUT.obj
import math, random, sys
random.seed(11)
t=(1+5**0.5)/2
V=[(-1,t,0),(1,t,0),(-1,-t,0),(1,-t,0),(0,-1,t),(0,1,t),(0,-1,-t),(0,1,-t),(t,0,-1),(t,0,1),(-t,0,-1),(-t,0,1)]
F=[(0,11,5),(0,5,1),(0,1,7),(0,7,10),(0,10,11),(1,5,9),(5,11,4),(11,10,2),(10,7,6),(7,1,8),(3,9,4),(3,4,2),(3,2,6),(3,6,8),(3,8,9),(4,9,5),(2,4,11),(6,2,10),(8,6,7),(9,8,1)]
V=[tuple(c/math.sqrt(sum(x*x for x in v)) for c in v) for v in V]
for _ in range(5):
    cache={}; nf=[]
    def mid(a,b):
        k=(min(a,b),max(a,b))
        if k not in cache:
            p=[(V[a][i]+V[b][i])/2 for i in range(3)]; l=math.sqrt(sum(x*x for x in p)); V.append(tuple(x/l for x in p)); cache[k]=len(V)-1
        return cache[k]
    for a,b,c in F:
        ab,bc,ca=mid(a,b),mid(b,c),mid(c,a); nf+= [(a,ab,ca),(b,bc,ab),(c,ca,bc),(ab,bc,ca)]
    F=nf
planes=[]
for _ in range(9):
    z=random.uniform(-0.3,1); a=random.uniform(0,2*math.pi); r=math.sqrt(1-z*z)
    planes.append(((r*math.cos(a),z,r*math.sin(a)),random.uniform(0.55,0.8)))
waves=[(random.uniform(-1,1),random.uniform(-1,1),random.uniform(-1,1),random.uniform(0,6)) for _ in range(12)]
out=[]
for (x,y,z) in V:
    rr=1.0
    for (n,d) in planes:
        c=n[0]*x+n[1]*y+n[2]*z
        if c>1e-4: rr=min(rr,d/c)
    bump=sum(math.sin(3.0*(wx*x+wy*y+wz*z)+ph) for wx,wy,wz,ph in waves)/len(waves)
    crack=math.exp(-((math.sin(5*x+2*z)+0.4*y)**2)/0.02)+math.exp(-((math.sin(4*z-3*x)+0.2*y+0.3)**2)/0.015)
    rr*=1+0.05*bump-0.09*min(crack,1.0)
    out.append((1.3*x*rr,0.8*y*rr,1.0*z*rr))
with open(sys.argv[1] if len(sys.argv) > 1 else 'user_rock.obj', 'w') as f:
    f.write('# exported by a user tool: positions and faces only\n')
    for p in out: f.write('v %.5f %.5f %.5f\n'%p)
    for a,b,c in F: f.write('f %d %d %d\n'%(a+1,b+1,c+1))
print(len(out),len(F))
