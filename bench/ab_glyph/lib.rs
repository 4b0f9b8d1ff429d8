//! One call per glyph into ab_glyph_rasterizer: the segments of an outline (pixels, y down) drawn onto a
//! reused rasterizer, its coverage written as bytes. The segment layout is `PeerSegment` in peers.cpp.
use ab_glyph_rasterizer::{point, Rasterizer};

#[repr(C)]
pub struct Segment {
    kind: u32, // 1 line, 2 quadratic, 3 cubic
    p: [f32; 8],
}

pub struct Peer {
    raster: Rasterizer,
}

#[no_mangle]
pub extern "C" fn glyphscan_ab_new() -> *mut Peer {
    Box::into_raw(Box::new(Peer { raster: Rasterizer::new(0, 0) }))
}

/// # Safety
/// `peer` comes from glyphscan_ab_new and is freed once.
#[no_mangle]
pub unsafe extern "C" fn glyphscan_ab_free(peer: *mut Peer) {
    drop(Box::from_raw(peer));
}

/// # Safety
/// `segments` holds `count` segments and `out` width * height bytes.
#[no_mangle]
pub unsafe extern "C" fn glyphscan_ab_render(peer: *mut Peer, segments: *const Segment, count: usize, width: usize,
                                             height: usize, out: *mut u8) {
    let raster = &mut (*peer).raster;
    raster.reset(width, height);
    for s in std::slice::from_raw_parts(segments, count) {
        let p = &s.p;
        match s.kind {
            1 => raster.draw_line(point(p[0], p[1]), point(p[2], p[3])),
            2 => raster.draw_quad(point(p[0], p[1]), point(p[2], p[3]), point(p[4], p[5])),
            _ => raster.draw_cubic(point(p[0], p[1]), point(p[2], p[3]), point(p[4], p[5]), point(p[6], p[7])),
        }
    }
    let pixels = std::slice::from_raw_parts_mut(out, width * height);
    // Rounded by adding a half: f32::round is a call into libm on x86-64 without SSE4.1.
    raster.for_each_pixel(|i, alpha| pixels[i] = (alpha * 255.0 + 0.5) as u8);
}
