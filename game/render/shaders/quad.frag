// Entity, terrain and HUD shapes. The renderer prepends `#version 330 core` and `#define GROUP n`.
// Shape ids mirror render::Shape; flag bits mirror InstanceFlag. Output is premultiplied alpha.
// Compiled once per GROUP: 0 terrain, 1 walkers (hero, monsters), 2 items, 3 blocks and generators,
// 4 bolts, 5 HUD/text. llvmpipe runs every branch of an if-chain for every fragment, so one shader with
// all shapes cost 300+ ms a frame at 1280 x 720 on this machine class; split by group, each pixel only
// pays for the few shapes its batch can contain.
in vec2 vLocal;
in vec4 vColour;
flat in vec4 vStyle;
uniform sampler2D uFont;
uniform float uTime;
out vec4 fragColour;

const int kFloor = 0, kWall = 1, kDoor = 2, kExit = 3;
const int kHero = 10, kGrunt = 11, kGhost = 12, kThief = 13, kSnoBee = 14, kGenerator = 15;
const int kTreasure = 16, kFood = 17, kKey = 18, kPotion = 19, kIce = 20, kEgg = 21, kBolt = 22;
const int kPanel = 30, kGlyph = 31;
const int kPowered = 1, kAfraid = 2, kSliding = 4, kCarrying = 8, kHurt = 16;

vec4 acc = vec4(0.0);
void put(vec3 c, float a) { acc = vec4(c, 1.0) * a + acc * (1.0 - a); }
float cover(float d) { float w = max(fwidth(d), 1e-4); return clamp(0.5 - d / w, 0.0, 1.0); }
float sdCircle(vec2 p, float r) { return length(p) - r; }
float sdBox(vec2 p, vec2 b) { vec2 q = abs(p) - b; return length(max(q, 0.0)) + min(max(q.x, q.y), 0.0); }
float sdRoundBox(vec2 p, vec2 b, float r) { return sdBox(p, b - vec2(r)) - r; }
float sdSegment(vec2 p, vec2 a, vec2 b) {
    vec2 pa = p - a, ba = b - a;
    float h = clamp(dot(pa, ba) / dot(ba, ba), 0.0, 1.0);
    return length(pa - ba * h);
}
float sdHexagon(vec2 p, float r) {
    const vec3 k = vec3(-0.866025404, 0.5, 0.577350269);
    p = abs(p);
    p -= 2.0 * min(dot(k.xy, p), 0.0) * k.xy;
    p -= vec2(clamp(p.x, -k.z * r, k.z * r), r);
    return length(p) * sign(p.y);
}
// Body colour with light from the top-left; exactly the palette colour at the centre.
vec3 lit(vec3 c, vec2 p) { return c * (1.0 + 0.22 * dot(p, vec2(-0.7071, 0.7071))); }

void eyes(vec2 p, vec2 look, float spread, float y, float r, bool pupils) {
    for (int i = -1; i <= 1; i += 2) {
        vec2 c = vec2(float(i) * spread, y);
        put(vec3(1.0), cover(sdCircle(p - c, r)));
        if (pupils) put(vec3(0.04), cover(sdCircle(p - c - look * r * 0.45, r * 0.5)));
    }
}
void frightenedFace(vec2 p) {
    eyes(p, vec2(0.0), 0.22, 0.16, 0.09, false);
    float zig = abs(p.y + 0.28 - 0.06 * sin(p.x * 28.0)) - 0.035;
    put(vec3(1.0), cover(max(zig, abs(p.x) - 0.36)));
}

void main() {
    int shape = int(vStyle.x + 0.5);
    int flags = int(vStyle.z + 0.5);
    float param = vStyle.w;
    vec2 p = vLocal;
    vec3 base = vColour.rgb;
    vec3 dark = base * 0.28;
    bool afraid = (flags & kAfraid) != 0;
    vec2 look = vec2(cos(param), sin(param));

#if GROUP == 0
    if (shape == kFloor) {
        float edge = max(abs(p.x), abs(p.y));
        put(base * (edge > 0.94 ? 0.82 : 1.0), 1.0);
    } else if (shape == kWall) {
        // Three courses of bricks; the centre of a tile is always brick face (tests sample it).
        vec3 c = base;
        float course = p.y * 1.5;
        float row = floor(course + 0.5);
        float fy = fract(course + 0.5);
        float jointX = (row == 0.0) ? 0.6 : 0.0;
        bool mortar = fy < 0.06 || fy > 0.94 || abs(abs(p.x) - jointX) < 0.04;
        if (mortar) c = base * 0.55;
        else if (p.y > 0.9) c = base * 1.25;
        else if (p.y < -0.9) c = base * 0.7;
        put(c, 1.0);
    } else if (shape == kDoor) {
        vec3 c = base;
        if (abs(abs(p.x) - 0.33) < 0.035) c = base * 0.6;
        if (abs(abs(p.y) - 0.55) < 0.09) c = vec3(0.55, 0.55, 0.6);
        if (max(abs(p.x), abs(p.y)) > 0.9) c = base * 0.45;
        put(c, 1.0);
        put(vec3(0.08), cover(min(sdCircle(p - vec2(0.0, 0.08), 0.1), sdBox(p - vec2(0.0, -0.08), vec2(0.04, 0.12)))));
    } else if (shape == kExit) {
        float r = length(p);
        float ring = 0.5 + 0.5 * sin(r * 14.0 - uTime * 5.0);
        vec3 c = mix(base * 0.25, base, ring * (1.0 - 0.6 * r));
        if (max(abs(p.x), abs(p.y)) > 0.86) c = base * 0.8;
        put(c, 1.0);
    }
#elif GROUP == 1
    if (shape == kHero) {
        if ((flags & kPowered) != 0) {
            float pulse = 0.6 + 0.4 * sin(uTime * 10.0);
            float halo = abs(length(p) - 0.86) - 0.1;
            put(vec3(1.0, 0.85, 0.25), cover(halo) * pulse);
        }
        put(dark, cover(sdCircle(p, 0.76)));
        put(lit(base, p), cover(sdCircle(p, 0.7)));
        put(base * 0.6, cover(abs(length(p) - 0.62) - 0.035));
        // visor towards the facing direction (+x in the rotated quad)
        put(vec3(0.95, 0.98, 1.0), cover(sdCircle(p - vec2(0.38, 0.0), 0.17)));
        put(vec3(0.05, 0.1, 0.2), cover(sdCircle(p - vec2(0.44, 0.0), 0.08)));
    } else if (shape == kGrunt) {
        vec3 bone = vec3(0.93, 0.88, 0.75);
        for (int i = -1; i <= 1; i += 2) {
            float horn = sdSegment(p, vec2(float(i) * 0.33, 0.45), vec2(float(i) * 0.58, 0.88)) - 0.09;
            put(dark, cover(horn - 0.05));
            put(bone, cover(horn));
        }
        put(dark, cover(sdCircle(p, 0.76)));
        put(lit(base, p), cover(sdCircle(p, 0.7)));
        if (afraid) {
            frightenedFace(p);
        } else {
            eyes(p, look, 0.24, 0.16, 0.14, true);
            for (int i = -1; i <= 1; i += 2)
                put(vec3(0.1), cover(sdSegment(p, vec2(float(i) * 0.4, 0.38), vec2(float(i) * 0.1, 0.28)) - 0.045));
            put(vec3(0.12), cover(sdBox(p - vec2(0.0, -0.33), vec2(0.28, 0.06))));
        }
    } else if (shape == kGhost) {
        vec2 q = p - vec2(0.0, 0.05);
        float hem = -(q.y + 0.62 + 0.08 * sin(q.x * 14.0 + uTime * 8.0));
        float body = max(min(sdCircle(q - vec2(0.0, 0.08), 0.58), sdBox(q - vec2(0.0, -0.3), vec2(0.58, 0.38))), hem);
        put(dark, cover(body - 0.06) * vColour.a);
        put(lit(base, p), cover(body) * vColour.a);
        if (afraid) {
            frightenedFace(p);
        } else {
            for (int i = -1; i <= 1; i += 2) {
                vec2 e = (q - vec2(float(i) * 0.24, 0.2)) * vec2(1.0, 0.7);
                put(vec3(0.1, 0.08, 0.2), cover(sdCircle(e, 0.12)));
                put(vec3(0.6, 0.9, 1.0), cover(sdCircle(e - look * 0.05, 0.05)));
            }
        }
    } else if (shape == kThief) {
        put(dark, cover(sdCircle(p, 0.76)));
        float bodyD = sdCircle(p, 0.7);
        put(lit(base, p), cover(bodyD));
        put(vec3(0.07), cover(max(sdBox(p - vec2(0.0, 0.18), vec2(0.8, 0.11)), bodyD)));
        if (afraid) frightenedFace(p);
        else eyes(p, look, 0.24, 0.18, 0.085, true);
        if (!afraid) put(vec3(0.1), cover(sdSegment(p, vec2(-0.2, -0.3), vec2(0.2, -0.26)) - 0.035));
        if ((flags & kCarrying) != 0) {
            vec2 g = p - vec2(0.5, -0.48);
            float gem = (abs(g.x) + abs(g.y)) - 0.26;
            put(vec3(0.2, 0.15, 0.0), cover(gem - 0.06));
            put(vec3(1.0, 0.84, 0.2), cover(gem));
        }
    } else if (shape == kSnoBee) {
        for (int i = -1; i <= 1; i += 2) {
            put(vec3(0.1), cover(sdSegment(p, vec2(float(i) * 0.2, 0.5), vec2(float(i) * 0.42, 0.88)) - 0.035));
            put(base * 1.2, cover(sdCircle(p - vec2(float(i) * 0.42, 0.88), 0.1)));
        }
        float a = atan(p.y, p.x);
        float fuzz = 0.025 * sin(a * 12.0 + uTime * 6.0);
        float hex = sdHexagon(p, 0.62) - fuzz;
        put(dark, cover(hex - 0.06));
        put(lit(base, p), cover(hex));
        if (afraid) frightenedFace(p);
        else {
            eyes(p, look, 0.22, 0.14, 0.13, true);
            put(vec3(0.1), cover(sdCircle(p - vec2(0.0, -0.3), 0.1)));
        }
    }
    if ((flags & kHurt) != 0 && shape >= kHero && shape <= kSnoBee) acc.rgb = mix(acc.rgb, vec3(acc.a), 0.55);
#elif GROUP == 2
    if (shape == kTreasure) {
        float gem = (abs(p.x) * 0.9 + abs(p.y)) - 0.62;
        put(vec3(0.25, 0.17, 0.0), cover(gem - 0.08));
        vec3 c = base;
        if (p.y > 0.0 && p.x < 0.0) c = base * 1.2;
        if (p.y < 0.0 && p.x > 0.0) c = base * 0.72;
        put(c, cover(gem));
        float tw = 0.5 + 0.5 * sin(uTime * 3.0 + 0.7);
        put(vec3(1.0), cover(sdCircle(p - vec2(-0.18, 0.2), 0.07)) * tw);
    } else if (shape == kFood) {
        put(vec3(0.25, 0.16, 0.05), cover(sdSegment(p, vec2(0.0, 0.3), vec2(0.08, 0.7)) - 0.05));
        vec2 l = (p - vec2(0.26, 0.58)) * vec2(1.0, 1.8);
        put(vec3(0.25, 0.7, 0.2), cover(sdCircle(l, 0.18)));
        float apple = min(sdCircle(p - vec2(-0.2, -0.08), 0.46), sdCircle(p - vec2(0.2, -0.08), 0.46));
        put(base * 0.3, cover(apple - 0.07));
        put(lit(base, p), cover(apple));
        put(vec3(1.0, 0.85, 0.85), cover(sdCircle(p - vec2(-0.25, 0.12), 0.08)));
    } else if (shape == kKey) {
        float ring = abs(sdCircle(p - vec2(-0.38, 0.0), 0.24)) - 0.1;
        float shaft = sdSegment(p, vec2(-0.15, 0.0), vec2(0.7, 0.0)) - 0.08;
        float teeth = min(sdBox(p - vec2(0.45, -0.16), vec2(0.05, 0.14)), sdBox(p - vec2(0.62, -0.14), vec2(0.05, 0.12)));
        float key = min(min(ring, shaft), teeth);
        put(vec3(0.25, 0.2, 0.0), cover(key - 0.07));
        put(lit(base, p), cover(key));
    } else if (shape == kPotion) {
        float flask = min(sdCircle(p - vec2(0.0, -0.2), 0.48), sdBox(p - vec2(0.0, 0.36), vec2(0.14, 0.22)));
        put(vec3(0.1), cover(flask - 0.07));
        put(vec3(0.85, 0.9, 0.95), cover(flask));
        float liquid = max(flask + 0.06, p.y + 0.05 - 0.04 * sin(p.x * 10.0 + uTime * 3.0));
        put(lit(base, p), cover(liquid));
        put(vec3(0.45, 0.28, 0.1), cover(sdBox(p - vec2(0.0, 0.62), vec2(0.18, 0.08))));
        float bubble = fract(uTime * 0.7);
        put(vec3(1.0), cover(sdCircle(p - vec2(0.12, -0.45 + 0.35 * bubble), 0.05)) * (1.0 - bubble));
    } else if (shape == kEgg) {
        float t = clamp(param, 0.0, 1.0);
        vec2 q = p - vec2(0.05 * t * t * sin(uTime * 40.0), 0.0);
        float egg = sdCircle(q * vec2(1.0 / 0.55, 1.0 / 0.68) * vec2(1.0, q.y > 0.0 ? 0.92 : 1.0), 1.0) * 0.55;
        put(vec3(0.3, 0.25, 0.15), cover(egg - 0.07));
        put(lit(base, p), cover(egg));
        put(vec3(0.85, 0.55, 0.3), cover(sdCircle(q - vec2(-0.18, 0.2), 0.07)));
        put(vec3(0.85, 0.55, 0.3), cover(sdCircle(q - vec2(0.2, -0.15), 0.06)));
        if (t > 0.6) {
            float crack = abs(q.y - 0.08 * sin(q.x * 20.0)) - 0.025;
            put(vec3(0.2), cover(max(crack, egg + 0.05)));
        }
    }
#elif GROUP == 3
    if (shape == kGenerator) {
        // A spawner pit: a frame in its kind's colour around a dark core that dims as it takes damage.
        put(vec3(0.05), cover(sdBox(p, vec2(0.95))));
        put(base * 0.85, cover(abs(sdBox(p, vec2(0.78))) - 0.13));
        float core = 0.35 + 0.65 * clamp(param, 0.0, 1.0);
        float pulse = 0.75 + 0.25 * sin(uTime * 4.0);
        put(base * core * pulse, cover(sdCircle(p, 0.36)));
        put(vec3(0.05), cover(abs(p.x) - 0.04) * cover(sdCircle(p, 0.5)));
        put(vec3(0.05), cover(abs(p.y) - 0.04) * cover(sdCircle(p, 0.5)));
        for (int i = 0; i < 4; ++i) {
            vec2 c = vec2(i < 2 ? -0.78 : 0.78, (i % 2) == 0 ? -0.78 : 0.78);
            put(base * 1.3, cover(sdCircle(p - c, 0.09)));
        }
    } else if (shape == kIce) {
        bool sliding = (flags & kSliding) != 0;
        vec3 c = sliding ? min(base * 1.15, vec3(1.0)) : base;
        put(c * 0.45, cover(sdRoundBox(p, vec2(0.96), 0.14)));
        put(c, cover(sdRoundBox(p, vec2(0.88), 0.1)));
        put(min(c * 1.18, vec3(1.0)), cover(sdRoundBox(p - vec2(-0.08, 0.08), vec2(0.62), 0.08)));
        float glint = abs(p.x + p.y - 0.5) - 0.05;
        put(vec3(1.0), cover(max(glint, sdRoundBox(p, vec2(0.7), 0.08))) * 0.8);
        if (sliding) {
            float streak = abs(fract((p.x - p.y) * 3.0 - uTime * 6.0) - 0.5) - 0.06;
            put(vec3(1.0), cover(max(streak, sdRoundBox(p, vec2(0.88), 0.1))) * 0.35);
        }
    }
#elif GROUP == 4
    if (shape == kBolt) {
        float r = length(p);
        put(base, clamp(1.0 - r, 0.0, 1.0) * 0.8);
        put(vec3(1.0), cover(length(p * vec2(1.0, 1.6)) - 0.4));
    }
#else
    if (shape == kPanel) {
        put(base, vColour.a);
    } else if (shape == kGlyph) {
        // Screen space: corner y = -1 is the top of the glyph.
        int gx = clamp(int((p.x * 0.5 + 0.5) * 5.0), 0, 4);
        int gy = clamp(int((p.y * 0.5 + 0.5) * 7.0), 0, 6);
        float ink = texelFetch(uFont, ivec2(int(param + 0.5) * 5 + gx, gy), 0).r;
        put(base, ink * vColour.a);
    }
#endif
    fragColour = acc;
}
