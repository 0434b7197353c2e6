#!/usr/bin/env python3
# Writes the binary seed inputs of fuzz_shading and fuzz_fast (fuzz/corpus/shading, fuzz/corpus/fast):
# each is a byte string in the order fuzz/harness/shading_check.cpp and fast_check.cpp read it
# (choices are one byte, floats four bytes big-endian). Run from fuzz/corpus: python3 ../make_binary_seeds.py
# Not needed to build or test: the seeds are committed; this says what they contain.
import struct, random, os
def f(*vals): return b''.join(struct.pack('>f', v) for v in vals)
def c(k): return bytes([k])
random.seed(5)
# shading seeds: model, display, ambient, count, lights..., material, x, n, e
def shading(model, lights, rd=(0.7,0.5,0.3), rs=(0.5,0.5,0.5), p=32.0, x=(0,0,0), n=(0,0,1), e=(0.3,0,1), amb=(0.05,0.05,0.05)):
    b = c(model) + c(0) + f(*amb) + c(len(lights)-1)
    for L in lights: b += L
    return b + f(*rd) + f(*rs) + f(p) + f(*x) + f(*n) + f(*e)
directional = lambda d=(0.5,0.5,1), I=(1,1,1): c(0)+f(*d)+f(*I)
point = lambda pos=(1,1,2), I=(1,1,1), a=(1,0.1,0.01): c(1)+f(*pos)+f(*I)+f(*a)
spot = lambda pos=(0,0,3), ax=(0,0,-1), cut=30.0, ex=4.0, I=(1,1,1), a=(1,0,0): c(2)+f(*pos)+f(*ax)+f(cut)+f(ex)+f(*I)+f(*a)
gonio = lambda: c(3)+f(0,2,0)+f(0,-1,0)+f(1,1,1)+f(1,0,0)+c(2)+c(1)+f(1,0.5,0.1)+f(1,0.4,0.1)+c(1)
area = lambda: c(4)+f(0,2,0)+f(1,0,0)+f(0,0,1)+f(1,1,1)+c(8)+c(0)
seeds = {
 'blinn-point': shading(2, [point()]),
 'phong-spot-directional': shading(1, [spot(), directional()]),
 'lambert-all': shading(0, [gonio(), area(), point()]),
 'huge-exponent': shading(1, [directional((1,0,1))], p=1e9, e=(-1,0,1)),
 'subnormal-normal': shading(2, [point((0,0,1e-30), (1e30,1e30,1e30), (0,0,1))], n=(0,0,1e-42)),
 'opposite-l-e': shading(2, [directional((1,0,1))], e=(-1,0,-1)),
 'tiny-cone': shading(0, [spot((0,0,0),(0,0,-1),1e-9,1e9)], x=(0,0,-5), n=(0,0,1)),
}
os.makedirs('shading', exist_ok=True)
for k, v in seeds.items(): open('shading/'+k, 'wb').write(v)
# fast seeds: model, display, ambient, camera pos, camera dir, viewer, count, lights, objects, pixels
def fast(model, lights, objects, pixels, viewer=0, cam=(0,0,8), camdir=(0,0,-1), amb=(0.05,0.05,0.05)):
    b = c(model) + c(0) + f(*amb) + f(*cam) + f(*camdir) + c(viewer) + c(len(lights)-1)
    for L in lights: b += L
    b += c(len(objects)-1)
    for rd, rs, p in objects: b += f(*rd) + f(*rs) + f(p)
    b += c(len(pixels)-1)
    for pos, n, obj in pixels: b += f(*pos) + f(*n) + c(obj + 1)
    return b
fdir = lambda d=(0.3,0.5,0.8), I=(0.4,0.4,0.4): c(0)+f(*d)+f(*I)
fpoint = lambda pos=(2,1.5,2), I=(0.6,0.2,0.2), a=(1,0.2,0.1): c(1)+f(*pos)+f(*I)+f(*a)
fspot = lambda pos=(-1.5,2,3), ax=(0.6,-0.8,-3), cut=30.0, ex=20.0, I=(0.9,0.9,0.8), a=(1,0.2,0.1): c(2)+f(*pos)+f(*ax)+f(cut)+f(ex)+f(*I)+f(*a)
def sphere_pixels(k):
    out = []
    for i in range(k):
        t = 2*3.14159*i/k
        n = (0.6*__import__('math').cos(t), 0.6*__import__('math').sin(t), 0.8)
        out.append((n, n, 0))
    return out
fseeds = {
 'design-scene': fast(2, [fdir(), fpoint(), fspot()], [((0.7,0.55,0.45),(0.5,0.5,0.5),32.0)], sphere_pixels(12)),
 'infinite-viewer': fast(1, [fdir(), fdir((0,1,0))], [((0.5,0.5,0.5),(1,1,1),100.0)], sphere_pixels(8), viewer=1),
 'extremes': fast(2, [fpoint((0,0,1.00001),(1e30,1e30,1e30),(0,0,1)), fspot((0,0,3),(0,0,-1),1e-6,1e9,(1e30,0,1e30),(0,0,1))],
                  [((1e30,0,1),(1,1,1),1e9), ((0,0,0),(0,0,0),0.0)], sphere_pixels(10) + [((0,0,-1e15),(0,1,0),1)]),
 'background-only': fast(0, [fdir()], [((1,1,1),(0,0,0),1.0)], [((0,0,0),(0,0,1),-1)]),
}
os.makedirs('fast', exist_ok=True)
for k, v in fseeds.items(): open('fast/'+k, 'wb').write(v)
