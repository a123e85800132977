//! A mesh in the formats other tools read: binary STL, OBJ, PLY (binary, with vertex colours from the
//! model's attributes when it has them) and VRML 2, as hfp writes it. Writers take any `Write`; the
//! CLI opens the file.

use super::Mesh;
use std::io::{self, Write};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    Stl,
    Obj,
    Ply,
    Vrml,
}

impl Format {
    /// The format a file name's extension names (case-insensitive).
    pub fn from_extension(ext: &str) -> Option<Format> {
        match ext.to_ascii_lowercase().as_str() {
            "stl" => Some(Format::Stl),
            "obj" => Some(Format::Obj),
            "ply" => Some(Format::Ply),
            "wrl" | "vrml" => Some(Format::Vrml),
            _ => None,
        }
    }
}

pub fn write(m: &Mesh, f: Format, w: &mut impl Write) -> io::Result<()> {
    match f {
        Format::Stl => stl(m, w),
        Format::Obj => obj(m, w),
        Format::Ply => ply(m, w),
        Format::Vrml => vrml(m, w),
    }
}

fn stl(m: &Mesh, w: &mut impl Write) -> io::Result<()> {
    let mut header = [0u8; 80];
    let title = b"hypercast binary STL";
    header[..title.len()].copy_from_slice(title);
    w.write_all(&header)?;
    let count = u32::try_from(m.triangles.len())
        .map_err(|_| io::Error::other("more triangles than binary STL can hold"))?;
    w.write_all(&count.to_le_bytes())?;
    for t in &m.triangles {
        let [a, b, c] = t.map(|i| m.vertices[i as usize]);
        let n = (b - a).cross(c - a).normalize_or_zero();
        for v in [n, a, b, c] {
            for k in 0..3 {
                w.write_all(&(v[k] as f32).to_le_bytes())?;
            }
        }
        w.write_all(&[0, 0])?;
    }
    Ok(())
}

fn obj(m: &Mesh, w: &mut impl Write) -> io::Result<()> {
    writeln!(w, "# hypercast: {} triangles", m.triangles.len())?;
    for (i, v) in m.vertices.iter().enumerate() {
        match &m.colours {
            // The common extension that viewers read: colour after the position.
            Some(c) => writeln!(
                w,
                "v {} {} {} {} {} {}",
                v.x, v.y, v.z, c[i][0], c[i][1], c[i][2]
            )?,
            None => writeln!(w, "v {} {} {}", v.x, v.y, v.z)?,
        }
    }
    for t in &m.triangles {
        writeln!(w, "f {} {} {}", t[0] + 1, t[1] + 1, t[2] + 1)?;
    }
    Ok(())
}

fn ply(m: &Mesh, w: &mut impl Write) -> io::Result<()> {
    writeln!(w, "ply\nformat binary_little_endian 1.0\ncomment hypercast")?;
    writeln!(w, "element vertex {}", m.vertices.len())?;
    writeln!(w, "property float x\nproperty float y\nproperty float z")?;
    if m.colours.is_some() {
        writeln!(
            w,
            "property uchar red\nproperty uchar green\nproperty uchar blue"
        )?;
    }
    writeln!(w, "element face {}", m.triangles.len())?;
    writeln!(w, "property list uchar int vertex_indices\nend_header")?;
    for (i, v) in m.vertices.iter().enumerate() {
        for k in 0..3 {
            w.write_all(&(v[k] as f32).to_le_bytes())?;
        }
        if let Some(c) = &m.colours {
            w.write_all(&c[i].map(|x| (x * 255.0).round() as u8))?;
        }
    }
    for t in &m.triangles {
        w.write_all(&[3])?;
        for &i in t {
            w.write_all(&(i as i32).to_le_bytes())?;
        }
    }
    Ok(())
}

/// hfp's layout: one `Shape` with an `IndexedFaceSet`, in hfp's default face colour (50, 200, 80).
fn vrml(m: &Mesh, w: &mut impl Write) -> io::Result<()> {
    writeln!(
        w,
        "#VRML V2.0 utf8\n# hypercast: {} triangles",
        m.triangles.len()
    )?;
    writeln!(w, "Shape {{\n  appearance Appearance {{")?;
    writeln!(
        w,
        "    material Material {{ diffuseColor 0.196 0.784 0.314 }}\n  }}"
    )?;
    writeln!(
        w,
        "  geometry IndexedFaceSet {{\n    solid TRUE\n    ccw TRUE"
    )?;
    writeln!(w, "    coord Coordinate {{ point [")?;
    for v in &m.vertices {
        writeln!(w, "      {} {} {},", v.x, v.y, v.z)?;
    }
    writeln!(w, "    ] }}\n    coordIndex [")?;
    for t in &m.triangles {
        writeln!(w, "      {}, {}, {}, -1,", t[0], t[1], t[2])?;
    }
    writeln!(w, "    ]")?;
    if let Some(c) = &m.colours {
        writeln!(w, "    colorPerVertex TRUE\n    color Color {{ color [")?;
        for c in c {
            writeln!(w, "      {} {} {},", c[0], c[1], c[2])?;
        }
        writeln!(w, "    ] }}")?;
    }
    writeln!(w, "  }}\n}}")
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;

    fn square() -> Mesh {
        Mesh {
            vertices: vec![DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y],
            triangles: vec![[0, 1, 2], [0, 2, 3]],
            colours: Some(vec![[1.0, 0.0, 0.0]; 4]),
            grid: None,
            crossings: 0,
        }
    }

    #[test]
    fn binary_stl_has_its_size_and_count() {
        let mut out = Vec::new();
        write(&square(), Format::Stl, &mut out).unwrap();
        assert_eq!(out.len(), 84 + 2 * 50);
        assert_eq!(u32::from_le_bytes(out[80..84].try_into().unwrap()), 2);
        // The first triangle's normal is +z.
        assert_eq!(f32::from_le_bytes(out[92..96].try_into().unwrap()), 1.0);
    }

    #[test]
    fn text_formats_list_every_vertex_and_face() {
        let mut obj_out = Vec::new();
        write(&square(), Format::Obj, &mut obj_out).unwrap();
        let text = String::from_utf8(obj_out).unwrap();
        assert_eq!(text.lines().filter(|l| l.starts_with("v ")).count(), 4);
        assert!(text.contains("f 1 3 4"), "{text}");
        let mut wrl = Vec::new();
        write(&square(), Format::Vrml, &mut wrl).unwrap();
        let text = String::from_utf8(wrl).unwrap();
        assert!(text.starts_with("#VRML V2.0 utf8"));
        assert!(text.contains("0, 2, 3, -1,") && text.contains("colorPerVertex TRUE"));
    }

    #[test]
    fn ply_header_declares_colours_and_the_body_fits_it() {
        let mut out = Vec::new();
        write(&square(), Format::Ply, &mut out).unwrap();
        let end = out.windows(11).position(|w| w == b"end_header\n").unwrap() + 11;
        let header = String::from_utf8(out[..end].to_vec()).unwrap();
        assert!(header.contains("element vertex 4") && header.contains("property uchar red"));
        assert_eq!(out.len() - end, 4 * (12 + 3) + 2 * 13);
        assert_eq!(&out[end + 12..end + 15], &[255, 0, 0]);
    }
}
