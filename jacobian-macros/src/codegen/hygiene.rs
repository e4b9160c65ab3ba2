//! The generated code must not depend on what the user's crate has in scope: it names only
//! `::jacobian::__private::*` and `::core::*`. The emitters write `Option`, `Some` and
//! `None` for readability; this pass makes them `::core::option::Option::*` paths, so that
//! a crate with its own `Some`, or with `#![no_implicit_prelude]`, compiles the same code.

use proc_macro2::{Group, Ident, Punct, Spacing, TokenStream, TokenTree};

/// `tokens` with every bare `Option`, `Some` and `None` (not already the last segment of a
/// path) written as a path from `::core`.
pub fn absolute_paths(tokens: TokenStream) -> TokenStream {
    let mut out: Vec<TokenTree> = Vec::new();
    for tt in tokens {
        match tt {
            TokenTree::Group(g) => {
                let mut inner = Group::new(g.delimiter(), absolute_paths(g.stream()));
                inner.set_span(g.span());
                out.push(TokenTree::Group(inner));
            }
            TokenTree::Ident(id) if is_prelude_option(&id) && !after_path_separator(&out) && !after_dot(&out) => {
                let span = id.span();
                for segment in ["core", "option", "Option"] {
                    out.push(TokenTree::Punct(Punct::new(':', Spacing::Joint)));
                    out.push(TokenTree::Punct(Punct::new(':', Spacing::Alone)));
                    out.push(TokenTree::Ident(Ident::new(segment, span)));
                }
                if id != "Option" {
                    out.push(TokenTree::Punct(Punct::new(':', Spacing::Joint)));
                    out.push(TokenTree::Punct(Punct::new(':', Spacing::Alone)));
                    out.push(TokenTree::Ident(id));
                }
            }
            other => out.push(other),
        }
    }
    out.into_iter().collect()
}

/// `self.None` is a field (a parameter of that name), not the variant.
fn after_dot(out: &[TokenTree]) -> bool {
    matches!(out.last(), Some(TokenTree::Punct(p)) if p.as_char() == '.')
}

fn is_prelude_option(id: &Ident) -> bool {
    id == "Option" || id == "Some" || id == "None"
}

/// Whether the tokens so far end in `::` (then the identifier is already part of a path);
/// a single `:` (a field's `task: None`) is not a path.
fn after_path_separator(out: &[TokenTree]) -> bool {
    match out {
        [.., TokenTree::Punct(a), TokenTree::Punct(b)] => a.as_char() == ':' && a.spacing() == Spacing::Joint && b.as_char() == ':',
        _ => false,
    }
}

#[cfg(test)]
mod tests {
    use super::absolute_paths;
    use quote::quote;

    #[test]
    fn prelude_options_become_core_paths_and_paths_stay() {
        let tokens = absolute_paths(quote!(fn f() -> Option<T> { if x { return None; } Some(::core::option::Option::Some(1)) }));
        let text = tokens.to_string().replace(' ', "");
        assert_eq!(text, "fnf()->::core::option::Option<T>{ifx{return::core::option::Option::None;}::core::option::Option::Some(::core::option::Option::Some(1))}");
        // A field's value after a single colon is not a path yet.
        let text = absolute_paths(quote!(S { task: None, det: Some(1) })).to_string().replace(' ', "");
        assert_eq!(text, "S{task:::core::option::Option::None,det:::core::option::Option::Some(1)}");
    }
}
